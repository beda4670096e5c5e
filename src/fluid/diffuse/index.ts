/** Spray, foam and bubbles (Ihmsen et al. 2012): the CPU reference; the GPU twin is gpu/gpuDiffuse.ts. */
export { DiffuseParticles } from './diffuseParticles';
export {
  DiffuseKind,
  clampMap,
  diffuseCapacity,
  dragShare,
  resolveDiffuseParams,
  type DiffuseCounts,
  type DiffuseParams,
} from './diffuseParams';
export type { DiffuseFluid } from './potentials';
