import type { RouteStep } from './autopilot';

/** The autopilot's route through each shipped level (see docs/levels.md for the layouts). */
export const ROUTES: Record<string, RouteStep[]> = {
  'level-1': [
    { to: [0, 8], speed: 5 },
    { to: [0, 31.5], speed: 6 },
    { rotate: 1 },
    { to: [17, 32], speed: 5 },
    { to: [24, 32], speed: 3 },
    { to: [30, 32], speed: 3, stop: true, radius: 0.3 },
  ],
};
