import { MeshBuilder, add, scale, type Rgb, type Vec } from './meshBuilder';
import { SPECIES_SIZE, type TreeSpecies } from './placement';
import { mulberry32 } from '../../core/random';

/**
 * The nature meshes, generated once per level from a seed (pure: tested in Node). Each is one
 * mesh with vertex colours, drawn as thin instances: one draw per species. Trunks and branches are
 * tapered tubes, foliage lumpy low-poly clusters; a tree stays under 600 triangles.
 */

const BARK: Rgb = [0.36, 0.25, 0.16];
const BARK_DARK: Rgb = [0.27, 0.19, 0.12];
const BIRCH_BARK: Rgb = [0.9, 0.88, 0.82];
const BIRCH_MARK: Rgb = [0.22, 0.2, 0.18];

function mix(a: Rgb, b: Rgb, t: number): Rgb {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

/** A spruce: a straight trunk, whorls of drooping branches with needle clusters, narrowing upward. */
function conifer(m: MeshBuilder, random: () => number): void {
  const { height } = SPECIES_SIZE.conifer;
  m.tube([0, 0, 0], [0, height * 0.92, 0], 0.22, 0.05, 6, BARK, BARK_DARK);
  const needles: Rgb = [0.12, 0.3, 0.17];
  const whorls = 4;
  for (let w = 0; w < whorls; w++) {
    const t = w / whorls;
    const y = height * (0.25 + 0.7 * t);
    const reach = 2.1 * (1 - t * 0.8);
    const branches = 5 - Math.floor(t * 2);
    const turn = random() * Math.PI * 2;
    for (let b = 0; b < branches; b++) {
      const a = turn + (b / branches) * Math.PI * 2;
      const dir: Vec = [Math.cos(a), 0, Math.sin(a)];
      const tip = add([0, y - reach * 0.35, 0], scale(dir, reach));
      m.tube([0, y, 0], tip, 0.06, 0.02, 3, BARK_DARK);
      const mid = add([0, y - reach * 0.2, 0], scale(dir, reach * 0.6));
      m.blob(
        mid,
        [reach * 0.55, 0.35 + 0.15 * (1 - t), reach * 0.55],
        mix(needles, [0.2, 0.4, 0.22], random() * 0.5),
        random,
        0.3,
      );
    }
  }
  m.blob([0, height * 0.95, 0], [0.35, 0.7, 0.35], needles, random, 0.2);
}

/** An oak-like broadleaf: a short trunk forking into rising branches, each ending in leaf clusters. */
function broadleaf(m: MeshBuilder, random: () => number): void {
  const { height } = SPECIES_SIZE.broadleaf;
  const crown = 2.8; // branch reach; the leaf clusters add up to 1.6 m (SPECIES_SIZE holds the total)
  const fork = height * 0.4;
  m.tube([0, 0, 0], [0, fork, 0], 0.3, 0.2, 7, BARK, BARK_DARK);
  const leaves: Rgb = [0.24, 0.45, 0.18];
  const branches = 4;
  for (let b = 0; b < branches; b++) {
    const a = (b / branches) * Math.PI * 2 + random() * 0.8;
    const out = crown * (0.55 + random() * 0.25);
    const tip: Vec = [Math.cos(a) * out, height * (0.68 + random() * 0.12), Math.sin(a) * out];
    m.tube([0, fork - 0.2, 0], tip, 0.15, 0.05, 4, BARK_DARK);
    for (let k = 0; k < 2; k++) {
      const r = 1.1 + random() * 0.5;
      const c = mix(leaves, [0.42, 0.55, 0.2], random() * 0.6);
      m.blob(
        add(tip, [(random() - 0.5) * 1.2, k * 0.7, (random() - 0.5) * 1.2]),
        [r, r * 0.8, r],
        c,
        random,
        0.3,
      );
    }
  }
  m.blob([0, height - 1.1, 0], [1.5, 1.1, 1.5], leaves, random, 0.25);
}

/** A birch: a slim white trunk with dark marks, a slight lean, small bright clusters up high. */
function birch(m: MeshBuilder, random: () => number): void {
  const { height } = SPECIES_SIZE.birch;
  const crown = 1.8; // cluster reach; SPECIES_SIZE holds the total with the clusters
  const rings = 5;
  let prev: Vec = [0, 0, 0];
  for (let i = 1; i <= rings; i++) {
    const t = i / rings;
    const next: Vec = [0.25 * t * t, height * 0.95 * t, 0.1 * t];
    m.tube(
      prev,
      next,
      0.16 * (1 - (t - 1 / rings) * 0.7),
      0.16 * (1 - t * 0.7),
      5,
      BIRCH_BARK,
      i % 2 ? BIRCH_MARK : BIRCH_BARK,
    );
    prev = next;
  }
  const leaves: Rgb = [0.42, 0.62, 0.24];
  const clusters = 7;
  for (let k = 0; k < clusters; k++) {
    const t = 0.45 + (k / clusters) * 0.5;
    const a = k * 2.4 + random();
    const out = crown * (0.3 + random() * 0.5) * (1.1 - t * 0.5);
    const c: Vec = [Math.cos(a) * out + 0.2, height * t + 0.3, Math.sin(a) * out];
    m.tube([0.25 * t * t, height * 0.95 * t, 0.1 * t], c, 0.05, 0.02, 3, BIRCH_BARK);
    m.blob(c, [0.75, 0.9, 0.75], mix(leaves, [0.6, 0.7, 0.3], random() * 0.5), random, 0.3);
  }
}

const BUILDERS: Record<TreeSpecies, (m: MeshBuilder, random: () => number) => void> = {
  conifer,
  broadleaf,
  birch,
};

export function treeGeometry(species: TreeSpecies, seed: number): MeshBuilder {
  const m = new MeshBuilder();
  BUILDERS[species](m, mulberry32(seed));
  return m;
}

/**
 * A floating island of radius 1 and depth 1 (scaled per instance): a grassy domed top and a
 * rocky underside narrowing to a point, lumpy.
 */
export function islandGeometry(seed: number): MeshBuilder {
  const random = mulberry32(seed);
  const m = new MeshBuilder();
  const n = 10;
  const grass: Rgb = [0.3, 0.5, 0.2];
  const soil: Rgb = [0.36, 0.28, 0.2];
  const stone: Rgb = [0.42, 0.4, 0.38];
  const rim: Vec[] = [];
  for (let i = 0; i < n; i++) {
    const a = (i / n) * Math.PI * 2;
    const r = 0.9 + random() * 0.2;
    rim.push([Math.cos(a) * r, 0, Math.sin(a) * r]);
  }
  // Top: a fan around a slightly raised centre.
  const centre = m.vertex([0, 0.08, 0], [0, 1, 0], grass);
  const top = rim.map((p) => m.vertex(p, [p[0] * 0.2, 1, p[2] * 0.2], grass));
  for (let i = 0; i < n; i++) m.triangle(centre, top[i], top[(i + 1) % n]);
  // Underside: the rim, a lumpy middle ring, a point.
  const side = rim.map((p) => m.vertex([p[0], -0.05, p[2]], [p[0], -0.2, p[2]], soil));
  const middle = rim.map((p) => {
    const k = 0.55 + random() * 0.2;
    return m.vertex([p[0] * k, -0.45 - random() * 0.15, p[2] * k], [p[0], -0.6, p[2]], stone);
  });
  const tip = m.vertex([0, -1, 0], [0, -1, 0], mix(stone, [0, 0, 0], 0.3));
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    m.triangle(side[i], middle[i], side[j]);
    m.triangle(side[j], middle[i], middle[j]);
    m.triangle(middle[i], tip, middle[j]);
  }
  return m;
}

/** A rock of radius about 1, flattened. */
export function rockGeometry(seed: number): MeshBuilder {
  const m = new MeshBuilder();
  m.blob([0, 0.25, 0], [1, 0.6, 0.85], [0.5, 0.49, 0.46], mulberry32(seed), 0.3, 0.3);
  return m;
}

/** A tuft of five grass blades (one triangle each, drawn double-sided), about 0.5 m tall. */
export function grassGeometry(seed: number): MeshBuilder {
  const random = mulberry32(seed);
  const m = new MeshBuilder();
  const rootColour: Rgb = [0.2, 0.36, 0.12];
  const tipColour: Rgb = [0.55, 0.72, 0.3];
  for (let i = 0; i < 5; i++) {
    const a = (i / 5) * Math.PI + random() * 0.5;
    const w = 0.07;
    const dx = Math.cos(a) * w;
    const dz = Math.sin(a) * w;
    const lean: Vec = [(random() - 0.5) * 0.3, 0.4 + random() * 0.25, (random() - 0.5) * 0.3];
    const n: Vec = [-dz, 0.3, dx];
    const p = [(random() - 0.5) * 0.3, 0, (random() - 0.5) * 0.3];
    const a0 = m.vertex([p[0] - dx, 0, p[2] - dz], n, rootColour);
    const a1 = m.vertex([p[0] + dx, 0, p[2] + dz], n, rootColour);
    const a2 = m.vertex(add([p[0], 0, p[2]], lean), n, tipColour);
    m.triangle(a0, a1, a2);
  }
  return m;
}

/** The ground far below: a disc of radius 1 (scaled), rings of vertices with mottled greens. */
export function groundGeometry(seed: number, rings = 8, segments = 24): MeshBuilder {
  const random = mulberry32(seed);
  const m = new MeshBuilder();
  const a: Rgb = [0.22, 0.38, 0.18];
  const b: Rgb = [0.34, 0.44, 0.22];
  const centre = m.vertex([0, 0, 0], [0, 1, 0], a);
  let previous: number[] = [];
  for (let r = 1; r <= rings; r++) {
    const ring: number[] = [];
    for (let s = 0; s < segments; s++) {
      const ang = (s / segments) * Math.PI * 2;
      const rad = r / rings;
      const y = (random() - 0.5) * 0.01;
      ring.push(m.vertex([Math.cos(ang) * rad, y, Math.sin(ang) * rad], [0, 1, 0], mix(a, b, random())));
    }
    for (let s = 0; s < segments; s++) {
      const t = (s + 1) % segments;
      if (r === 1) m.triangle(centre, ring[s], ring[t]);
      else {
        m.triangle(previous[s], ring[s], ring[t]);
        m.triangle(previous[s], ring[t], previous[t]);
      }
    }
    previous = ring;
  }
  return m;
}
