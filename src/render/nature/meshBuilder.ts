/**
 * A tiny geometry writer for the procedural nature meshes (pure, no Babylon: tested in Node).
 * Positions, normals and vertex colours (RGBA) in flat arrays, triangles counter-clockwise seen
 * from outside, the order Babylon's left-handed scene expects with its default side orientation.
 */
export type Rgb = readonly [number, number, number];
export type Vec = readonly [number, number, number];

export class MeshBuilder {
  readonly positions: number[] = [];
  readonly normals: number[] = [];
  readonly colors: number[] = [];
  readonly indices: number[] = [];

  get vertexCount(): number {
    return this.positions.length / 3;
  }

  get triangleCount(): number {
    return this.indices.length / 3;
  }

  vertex(p: Vec, n: Vec, c: Rgb): number {
    const len = Math.hypot(n[0], n[1], n[2]) || 1;
    this.positions.push(p[0], p[1], p[2]);
    this.normals.push(n[0] / len, n[1] / len, n[2] / len);
    this.colors.push(c[0], c[1], c[2], 1);
    return this.vertexCount - 1;
  }

  triangle(a: number, b: number, c: number): void {
    this.indices.push(a, b, c);
  }

  /**
   * A tapered tube from `from` to `to` (radii r0 → r1), `segments` around, no caps: trunks and
   * branches. `c1` colours the top ring (bark darkening, birch marks).
   */
  tube(from: Vec, to: Vec, r0: number, r1: number, segments: number, c0: Rgb, c1: Rgb = c0): void {
    const axis = sub(to, from);
    const [u, v] = basis(axis);
    const base = this.vertexCount;
    for (let ring = 0; ring < 2; ring++) {
      const centre = ring === 0 ? from : to;
      const r = ring === 0 ? r0 : r1;
      for (let i = 0; i < segments; i++) {
        const a = (i / segments) * Math.PI * 2;
        const n: Vec = add(scale(u, Math.cos(a)), scale(v, Math.sin(a)));
        this.vertex(add(centre, scale(n, r)), n, ring === 0 ? c0 : c1);
      }
    }
    for (let i = 0; i < segments; i++) {
      const j = (i + 1) % segments;
      const a0 = base + i;
      const a1 = base + j;
      const b0 = base + segments + i;
      const b1 = base + segments + j;
      this.triangle(a0, b0, a1);
      this.triangle(a1, b0, b1);
    }
  }

  /**
   * A lumpy ellipsoid (an icosahedron, each corner pushed in or out by up to `jitter`): leaf
   * clusters and rocks. 20 triangles.
   */
  blob(centre: Vec, radii: Vec, color: Rgb, random: () => number, jitter = 0.25, shade = 0.15): void {
    const base = this.vertexCount;
    for (const corner of ICOSAHEDRON_CORNERS) {
      const k = 1 + (random() * 2 - 1) * jitter;
      const p: Vec = [
        centre[0] + corner[0] * radii[0] * k,
        centre[1] + corner[1] * radii[1] * k,
        centre[2] + corner[2] * radii[2] * k,
      ];
      // Lower corners a little darker: a cheap self-shadow that reads as volume.
      const light = 1 - shade * (0.5 - corner[1] * 0.5);
      this.vertex(p, corner, [color[0] * light, color[1] * light, color[2] * light]);
    }
    for (const [a, b, c] of ICOSAHEDRON_FACES) this.triangle(base + a, base + c, base + b);
  }
}

export function add(a: Vec, b: Vec): Vec {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}
export function sub(a: Vec, b: Vec): Vec {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}
export function scale(a: Vec, k: number): Vec {
  return [a[0] * k, a[1] * k, a[2] * k];
}

/** Two unit vectors perpendicular to `axis` and to each other. */
function basis(axis: Vec): [Vec, Vec] {
  const len = Math.hypot(axis[0], axis[1], axis[2]) || 1;
  const w: Vec = scale(axis, 1 / len);
  const helper: Vec = Math.abs(w[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const u = cross(helper, w);
  const ul = Math.hypot(u[0], u[1], u[2]);
  const un: Vec = scale(u, 1 / ul);
  return [un, cross(w, un)];
}

function cross(a: Vec, b: Vec): Vec {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

const T = (1 + Math.sqrt(5)) / 2;
const RAW: Vec[] = [
  [-1, T, 0],
  [1, T, 0],
  [-1, -T, 0],
  [1, -T, 0],
  [0, -1, T],
  [0, 1, T],
  [0, -1, -T],
  [0, 1, -T],
  [T, 0, -1],
  [T, 0, 1],
  [-T, 0, -1],
  [-T, 0, 1],
];
const ICOSAHEDRON_CORNERS: Vec[] = RAW.map((p) => scale(p, 1 / Math.hypot(p[0], p[1], p[2])));
const ICOSAHEDRON_FACES: [number, number, number][] = [
  [0, 11, 5],
  [0, 5, 1],
  [0, 1, 7],
  [0, 7, 10],
  [0, 10, 11],
  [1, 5, 9],
  [5, 11, 4],
  [11, 10, 2],
  [10, 7, 6],
  [7, 1, 8],
  [3, 9, 4],
  [3, 4, 2],
  [3, 2, 6],
  [3, 6, 8],
  [3, 8, 9],
  [4, 9, 5],
  [2, 4, 11],
  [6, 2, 10],
  [8, 6, 7],
  [9, 8, 1],
];
