//! The `kiretsu` command line: run scenarios offline, for tests, tooling and for baking
//! crack animations.
//!
//! ```text
//! kiretsu simulate SCENARIO.json [--out STATE.json]
//! ```

use std::process::ExitCode;

use kiretsu::scenario::{state_json, Scenario};

const USAGE: &str = "usage:
  kiretsu simulate SCENARIO.json [--out STATE.json]
      run the scenario's actions and write the final state as JSON
      (to standard output without --out)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(msg)) => {
            eprintln!("kiretsu: {msg}\n{USAGE}");
            ExitCode::from(2)
        }
        Err(Failure::Input(msg)) => {
            eprintln!("kiretsu: error: {msg}");
            ExitCode::from(1)
        }
    }
}

enum Failure {
    Usage(String),
    Input(String),
}

/// Command-line flags after the subcommand: one positional argument and `--name value`s.
struct Args {
    input: String,
    flags: Vec<(String, String)>,
}

impl Args {
    fn parse(rest: &[String], known: &[&str]) -> Result<Args, Failure> {
        let mut input = None;
        let mut flags = Vec::new();
        let mut it = rest.iter();
        while let Some(a) = it.next() {
            if let Some(name) = a.strip_prefix("--") {
                if !known.contains(&name) {
                    return Err(Failure::Usage(format!("unknown option --{name}")));
                }
                let value = it
                    .next()
                    .ok_or_else(|| Failure::Usage(format!("--{name} needs a value")))?;
                flags.push((name.to_string(), value.clone()));
            } else if input.replace(a.clone()).is_some() {
                return Err(Failure::Usage(format!("unexpected argument {a}")));
            }
        }
        let input = input.ok_or_else(|| Failure::Usage("missing SCENARIO.json".into()))?;
        Ok(Args { input, flags })
    }

    fn flag(&self, name: &str) -> Option<&str> {
        self.flags
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    fn scenario(&self) -> Result<Scenario, Failure> {
        let text = std::fs::read_to_string(&self.input)
            .map_err(|e| Failure::Input(format!("cannot read {}: {e}", self.input)))?;
        Scenario::from_json(&text).map_err(|e| Failure::Input(format!("{}: {e}", self.input)))
    }
}

fn write_out(path: Option<&str>, text: &str) -> Result<(), Failure> {
    match path {
        Some(p) => {
            std::fs::write(p, text).map_err(|e| Failure::Input(format!("cannot write {p}: {e}")))
        }
        None => {
            println!("{text}");
            Ok(())
        }
    }
}

fn run(args: &[String]) -> Result<(), Failure> {
    let (cmd, rest) = args
        .split_first()
        .ok_or_else(|| Failure::Usage("missing command".into()))?;
    match cmd.as_str() {
        "simulate" => {
            let a = Args::parse(rest, &["out"])?;
            let scenario = a.scenario()?;
            let f = scenario
                .run()
                .map_err(|e| Failure::Input(format!("{}: {e}", a.input)))?;
            write_out(a.flag("out"), &state_json(&f))
        }
        "help" | "--help" | "-h" => {
            println!("{USAGE}");
            Ok(())
        }
        other => Err(Failure::Usage(format!("unknown command {other}"))),
    }
}
