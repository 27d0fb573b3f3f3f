// Ambient types for what Vite handles: style imports, and the Node modules the config uses.
declare module '*.css';
declare module 'node:url' {
  export function fileURLToPath(url: string | URL): string;
}
