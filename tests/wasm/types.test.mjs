// The package's TypeScript declarations: no `any` anywhere, and a consumer that uses every
// member (consumer.ts) type-checks under --strict while each misuse in it is rejected.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pkgDir, root } from './harness.mjs';

const strip = (ts) => ts.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');

test('the declarations have no `any`', () => {
  for (const file of ['kiretsu.d.ts', 'kiretsu_bg.wasm.d.ts']) {
    const code = strip(readFileSync(join(pkgDir, file), 'utf8'));
    const hits = code.split('\n').filter((l) => /\bany\b/.test(l));
    assert.deepEqual(hits, [], file);
  }
});

test('the declarations name the contract: FractureOptions, KiretsuEvent, BodyInfo, body geometry, outlines with holes, Symbol.dispose', () => {
  const dts = readFileSync(join(pkgDir, 'kiretsu.d.ts'), 'utf8');
  for (const want of [
    'export interface FractureOptions', 'export type KiretsuEvent', 'export interface BodyInfo',
    'constructor(outline: OutlineInput, options?: FractureOptions);',
    'export type OutlineInput = OutlineRing | OutlineRing[];', 'outlineRings(): Float64Array[];',
    'export function outlineFromAlpha(rgba: Uint8Array | Uint8ClampedArray, width: number, height: number, threshold?: number | null, tolerance?: number | null): Float64Array[];',
    'export function islandsFromAlpha(rgba: Uint8Array | Uint8ClampedArray, width: number, height: number, threshold?: number | null, tolerance?: number | null): Float64Array[][];',
    'strike(x: number, y: number, dx: number, dy: number, reach?: number | null): number;',
    'drainEvents(): KiretsuEvent[];', 'bodies(): BodyInfo[];', '[Symbol.dispose](): void;',
    'render(width: number, height: number, transforms?: Float64Array | null): Uint8ClampedArray;',
    'transformBuffer(rows: number): Float64Array;', 'stepSize: number;',
    'setTexture(rgba: Uint8Array | Uint8ClampedArray, width: number, height: number, rect?: [number, number, number, number] | Float64Array | null): void;',
    'setTexture(texture: null): void;',
    'readonly time: number;', 'readonly cellCount: number;',
    'cellAt(x: number, y: number): number | null;', 'body(id: number): BodyInfo | null;',
    'crackEdges(): Uint32Array;', 'crackBodies(): Uint32Array;', 'stepSize?: number;', 'parent: number;',
    'strikeMoved(transform: Float64Array | [number, number, number, number], x: number, y: number, dx: number, dy: number, reach?: number | null): number;',
    'export function initSync(', 'export default function',
    'export interface Polygons', 'export interface MassProperties', 'export interface BodyMesh',
    'bodyOutline(body: number): Polygons;',
    "convexParts(body: number, maxVertices?: number, frame?: 'world' | 'centroid'): Polygons;",
    'massProperties(body: number): MassProperties;',
    'mesh(body?: number, uvRect?: [number, number, number, number] | Float64Array): BodyMesh;',
    'static fromPattern(bytes: Uint8Array, options?: FractureOptions): Fracture;', 'patternBytes(): Uint8Array;',
    'static bakePattern(outline: OutlineInput, options?: FractureOptions): Uint8Array;',
    'export function buildPattern(outline: OutlineInput, options?: FractureOptions): Promise<Uint8Array>;',
    'export interface RefineOptions', 'refine?: RefineOptions | null;', 'refine(body: number): Fracture;',
    'refineStruck(body: number, x: number, y: number, dx: number, dy: number, reach?: number | null): Fracture;',
    'refineDebris(body: number, strike: number): Fracture | undefined;', 'readonly depth: number;',
  ]) {
    assert.ok(dts.includes(want), `missing: ${want}`);
  }
});

test('a strict consumer of every member type-checks with tsc', () => {
  const dir = mkdtempSync(join(tmpdir(), 'kiretsu-types-'));
  try {
    mkdirSync(join(dir, 'node_modules'));
    symlinkSync(pkgDir, join(dir, 'node_modules/kiretsu'), 'dir');
    cpSync(join(root, 'tests/wasm/consumer.ts'), join(dir, 'consumer.ts'));
    writeFileSync(join(dir, 'package.json'), '{"type": "module", "private": true}\n');
    writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({
      compilerOptions: {
        target: 'es2022', module: 'nodenext', moduleResolution: 'nodenext', strict: true,
        noEmit: true, lib: ['es2022', 'esnext.disposable', 'dom'], types: [],
        noUnusedLocals: true, exactOptionalPropertyTypes: true,
      },
      files: ['consumer.ts'],
    }));
    const tsc = join(root, 'node_modules/typescript/bin/tsc');
    try {
      execFileSync(process.execPath, [tsc, '-p', dir], { encoding: 'utf8', stdio: 'pipe' });
    } catch (e) {
      assert.fail(`tsc failed:\n${e.stdout}${e.stderr}`);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
