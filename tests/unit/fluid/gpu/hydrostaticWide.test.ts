import { describeGpuHydrostatics } from './hydrostaticCase';

// The widest tank in a file of its own: see hydrostaticCase.ts.
describeGpuHydrostatics([40]);
