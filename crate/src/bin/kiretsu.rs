//! The `kiretsu` command line: run scenarios offline, for tests, tooling and for baking
//! crack animations.
//!
//! ```text
//! kiretsu simulate SCENARIO.json [--out STATE.json] [--frames DIR --every N] [--size WxH]
//! kiretsu render SCENARIO.json --out FILE.png [--size WxH]
//! kiretsu bake SCENARIO.json --out FILE.kpat
//! ```

use std::process::ExitCode;

use kiretsu::render::{render, Style, View};
use kiretsu::scenario::{state_json, Action, Scenario};
use kiretsu::Fracture;

const USAGE: &str = "usage:
  kiretsu simulate SCENARIO.json [--out STATE.json] [--frames DIR [--every N] [--size WxH]]
      run the scenario's actions and write the final state as JSON (to standard output
      without --out); with --frames, also write DIR/frame_00000.png, ... : one picture
      every N steps (default 1) and one after each propagate or seek
  kiretsu render SCENARIO.json --out FILE.png [--size WxH]
      run the scenario's actions and draw the final state as a PNG (default 1280x720)
  kiretsu bake SCENARIO.json --out FILE.kpat
      build the scenario's pattern (its outline, cell size and seed) and write it baked,
      for Fracture.fromPattern (JS) or Pattern::from_bytes (Rust) to load in milliseconds";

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

impl Args {
    /// `--size WxH`, 1280×720 by default.
    fn size(&self) -> Result<(u32, u32), Failure> {
        let Some(v) = self.flag("size") else {
            return Ok((1280, 720));
        };
        let parsed = v.split_once(['x', 'X']).and_then(|(w, h)| {
            let (w, h) = (w.parse::<u32>().ok()?, h.parse::<u32>().ok()?);
            (w > 0 && h > 0 && w <= 16384 && h <= 16384).then_some((w, h))
        });
        parsed.ok_or_else(|| {
            Failure::Usage(format!(
                "--size needs WIDTHxHEIGHT, each 1 to 16384, got {v}"
            ))
        })
    }
}

/// Draws `f` with the default style and writes it as a PNG.
fn save_png(f: &Fracture, (w, h): (u32, u32), view: &View, path: &str) -> Result<(), Failure> {
    let pixmap = render(f, &Style::default(), view, &[])
        .ok_or_else(|| Failure::Input(format!("cannot make a {w}x{h} picture")))?;
    pixmap
        .save_png(path)
        .map_err(|e| Failure::Input(format!("cannot write {path}: {e}")))
}

/// Runs the scenario, writing a picture every `every` steps and after each propagate or
/// seek, into `dir` (created if missing). The view stays fixed on the whole object.
fn run_with_frames(
    scenario: &Scenario,
    input: &str,
    dir: &str,
    every: u64,
    (w, h): (u32, u32),
) -> Result<Fracture, Failure> {
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::Input(format!("cannot create {dir}: {e}")))?;
    let mut f = scenario
        .build()
        .map_err(|e| Failure::Input(format!("{input}: {e}")))?;
    let view = View::of(&f, w, h);
    let mut frame = 0u32;
    let mut shoot = |f: &Fracture| {
        let path = format!("{dir}/frame_{frame:05}.png");
        frame += 1;
        save_png(f, (w, h), &view, &path)
    };
    shoot(&f)?;
    for (i, action) in scenario.actions.iter().enumerate() {
        match action {
            Action::Steps(n) => {
                for k in 1..=*n {
                    f.step();
                    if k % every == 0 {
                        shoot(&f)?;
                    }
                }
            }
            _ => {
                scenario
                    .apply(&mut f, i)
                    .map_err(|e| Failure::Input(format!("{input}: {e}")))?;
                if !matches!(action, Action::Strike(_)) {
                    shoot(&f)?;
                }
            }
        }
    }
    Ok(f)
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
            let a = Args::parse(rest, &["out", "frames", "every", "size"])?;
            let scenario = a.scenario()?;
            let f = match a.flag("frames") {
                None => {
                    if a.flag("every").is_some() || a.flag("size").is_some() {
                        return Err(Failure::Usage("--every and --size go with --frames".into()));
                    }
                    scenario
                        .run()
                        .map_err(|e| Failure::Input(format!("{}: {e}", a.input)))?
                }
                Some(dir) => {
                    let every: u64 = match a.flag("every") {
                        None => 1,
                        Some(v) => v.parse().ok().filter(|&n| n > 0).ok_or_else(|| {
                            Failure::Usage(format!("--every needs a whole number ≥ 1, got {v}"))
                        })?,
                    };
                    let size = a.size()?;
                    run_with_frames(&scenario, &a.input, dir, every, size)?
                }
            };
            write_out(a.flag("out"), &state_json(&f))
        }
        "render" => {
            let a = Args::parse(rest, &["out", "size"])?;
            let out = a
                .flag("out")
                .ok_or_else(|| Failure::Usage("render needs --out FILE.png".into()))?;
            let (w, h) = a.size()?;
            let scenario = a.scenario()?;
            let f = scenario
                .run()
                .map_err(|e| Failure::Input(format!("{}: {e}", a.input)))?;
            save_png(&f, (w, h), &View::of(&f, w, h), out)
        }
        "bake" => {
            let a = Args::parse(rest, &["out"])?;
            let out = a
                .flag("out")
                .ok_or_else(|| Failure::Usage("bake needs --out FILE.kpat".into()))?;
            let f = a
                .scenario()?
                .build()
                .map_err(|e| Failure::Input(format!("{}: {e}", a.input)))?;
            std::fs::write(out, f.pattern().to_bytes())
                .map_err(|e| Failure::Input(format!("cannot write {out}: {e}")))
        }
        "help" | "--help" | "-h" => {
            println!("{USAGE}");
            Ok(())
        }
        other => Err(Failure::Usage(format!("unknown command {other}"))),
    }
}
