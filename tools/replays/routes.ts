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
  'level-2': [
    { to: [0, 12], speed: 4 },
    { to: [0, 22], speed: 4 },
    { to: [0, 25], speed: 4 },
    // Off the main line: the rock switcher, then into the slot behind the crate.
    { to: [-5, 31], speed: 3, stop: true, radius: 0.4 },
    { to: [1.5, 23.05], speed: 3, stop: true, radius: 0.2 },
    { to: [4.5, 23.05], speed: 2, stop: true, radius: 0.1 },
    { wait: 60 },
    // Push the crate straight onto the plate; the gate sinks.
    { push: 'crate', to: [4.5, 34], speed: 2.5, radius: 1.2 },
    // Brake, step left off the crate's line, then on to the sunk gate.
    { wait: 90 },
    { to: [1.2, 31.5], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 38], speed: 3 },
    { to: [0, 43], speed: 3 },
    // The paper switcher in its niche, then the fragile bridge.
    { to: [-3, 47.5], speed: 2, stop: true, radius: 0.4 },
    { to: [0, 50], speed: 3 },
    { to: [0, 62], speed: 4 },
    { to: [0, 66], speed: 3, stop: true, radius: 0.3 },
  ],
  'level-3': [
    // The ball arrives as paper: the wood switcher to the right, not the rock one to the left.
    { to: [2.8, 3], speed: 3, stop: true, radius: 0.4 },
    // Wood pushes the crate into the ditch and rolls across on it as it floats.
    { to: [0, 4.6], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 16], speed: 3 },
    { to: [0, 30], speed: 3 },
    { to: [0, 31.5], speed: 3 },
    // Rock to weigh down the plate, and rock again for the second pool: it rolls along the floor
    // under the barrier that stops a floating ball, then up the exit ramp.
    { to: [-3, 33], speed: 3, stop: true, radius: 0.4 },
    { to: [3, 36], speed: 3, stop: true, radius: 0.3 },
    { to: [0, 39.5], speed: 3 },
    { to: [0, 43], speed: 3 },
    { to: [0, 60], speed: 3 },
    { to: [0, 64], speed: 3, stop: true, radius: 0.3 },
  ],
  'level-5': [
    // The paper switcher on the corridor, then onto the first updraft and up to the terrace.
    { to: [0, 11], speed: 4 },
    { to: [0, 20.5], speed: 3, stop: true, radius: 0.3 },
    { riseAbove: 4, at: [0, 20.5] },
    { to: [0, 25], speed: 3 },
    { to: [0, 37], speed: 3, stop: true, radius: 0.3 },
    { rotate: 1 },
    // The gusty strip: set off as the gusts stop (40% of each 4 s).
    { to: [4.6, 37], speed: 2, stop: true, radius: 0.2 },
    { waitPhase: 0.4, period: 4 },
    { to: [14.5, 37], speed: 5 },
    { to: [19.5, 37], speed: 3 },
    // Over the chasm on the air bridge.
    { to: [36, 37], speed: 3 },
    { to: [40, 37], speed: 3, stop: true, radius: 0.4 },
    { to: [43, 37], speed: 2, stop: true, radius: 0.3 },
    { rotate: -1 },
    // The sweepers: set off as each leaves the path, to pass behind it.
    { to: [43, 42.9], speed: 2, stop: true, radius: 0.2 },
    { waitPhase: 0.25, period: 4 },
    { to: [43, 50.9], speed: 4, stop: true, radius: 0.3 },
    { waitPhase: 0.25, period: 5 },
    // Along the rail track, then down on the lift to the goal lawn.
    { to: [43, 57], speed: 3 },
    { to: [43, 69], speed: 3 },
    { to: [43, 73], speed: 2, stop: true, radius: 0.3 },
    { waitPhase: 0.97, period: 8 },
    { to: [43, 75.75], speed: 2, radius: 0.3 },
    { ride: { from: [43, 75.75], to: [43, 75.75], period: 8 }, untilPhase: 0.5 },
    { to: [43, 86], speed: 3, stop: true, radius: 0.3 },
  ],
  'level-6': [
    // Rock, the only ball that moves a 3.95 t block, then the block into the first pit.
    { to: [-2.5, 2], speed: 3, stop: true, radius: 0.4 },
    { to: [0, 6], speed: 2, stop: true, radius: 0.2 },
    { to: [0, 8.4], speed: 1.5, stop: true, radius: 0.1 },
    { push: 'block-1', to: [0, 13.4], speed: 2, radius: 0.15 },
    { wait: 60 },
    { to: [0, 17], speed: 2 },
    // Round block 2 to its west face, then east into the canal.
    { to: [-1.7, 24], speed: 2 },
    { to: [-1.7, 27], speed: 1.5, stop: true, radius: 0.15 },
    { push: 'block-2', to: [3.4, 27], speed: 2, radius: 0.15 },
    { wait: 60 },
    { to: [7, 27], speed: 2 },
    // Block 3 down the lane into the deep pit, then block 4 across and down after it.
    { to: [8.5, 30], speed: 2 },
    { to: [8.5, 34.4], speed: 1.5, stop: true, radius: 0.1 },
    { push: 'block-3', to: [8.5, 40.4], speed: 2, radius: 0.15 },
    { wait: 60 },
    { to: [8.5, 32.5], speed: 2, stop: true, radius: 0.3 },
    { to: [5.35, 32.5], speed: 2, stop: true, radius: 0.2 },
    { to: [5.35, 31], speed: 1.5, stop: true, radius: 0.1 },
    { push: 'block-4', to: [8.5, 31], speed: 2, radius: 0.1 },
    { wait: 60 },
    { to: [7.5, 29.5], speed: 2, stop: true, radius: 0.2 },
    { to: [8.5, 29.8], speed: 1.5, stop: true, radius: 0.1 },
    { push: 'block-4', to: [8.5, 40.4], speed: 2, radius: 0.15 },
    { wait: 60 },
    { to: [8.5, 44], speed: 2 },
    // Paper, up the updraft to the promenade.
    { to: [8.5, 47], speed: 2 },
    { to: [8.5, 53.8], speed: 2, stop: true, radius: 0.3 },
    { riseAbove: 5.5, at: [8.5, 53.8] },
    { to: [8.5, 58], speed: 3 },
    { to: [8.5, 66], speed: 2, stop: true, radius: 0.3 },
  ],
  'level-7': [
    // Rubber, the only ball the pads throw over the terrace wall.
    { to: [3, 3], speed: 3, stop: true, radius: 0.4 },
    { to: [0, 8], speed: 3 },
    { to: [0, 14.5], speed: 2, stop: true, radius: 0.3 },
    { riseAbove: 4, at: [0, 14.5] },
    { to: [0, 19], speed: 2 },
    // Wood stops the bouncing and pushes the block into the pit.
    { to: [0, 21], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 24.1], speed: 1.5, stop: true, radius: 0.1 },
    { push: 'block', to: [0, 30.4], speed: 2, radius: 0.15 },
    { wait: 60 },
    { to: [0, 34], speed: 2 },
    { to: [0, 36.5], speed: 2, stop: true, radius: 0.3 },
    // Rubber again, up the second pad, then the hops.
    { to: [0, 43.5], speed: 2, stop: true, radius: 0.3 },
    { riseAbove: 7, at: [0, 43.5] },
    { to: [0, 49], speed: 2 },
    { to: [0, 55], speed: 2 },
    { to: [0, 58], speed: 2.5, radius: 0.3 },
    { hopTo: [0, 62.5], landY: 6.5 },
    { hopTo: [0, 67], landY: 6.5 },
    { hopTo: [0, 71.5], landY: 6.5 },
    { hopTo: [0, 77], landY: 6.5 },
    // East along the beam, behind the sweeper.
    { to: [0, 82], speed: 2, stop: true, radius: 0.3 },
    { rotate: 1 },
    { to: [7.8, 82], speed: 2, stop: true, radius: 0.2 },
    { waitPhase: 0.78, period: 5 },
    { to: [16.5, 82], speed: 3 },
    { to: [19.5, 82], speed: 2, stop: true, radius: 0.3 },
  ],
  'level-8': [
    // Wood, then along the floating bridge that the paddle's waves rock.
    { to: [0, -2.5], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 1], speed: 2 },
    { to: [0, 10.5], speed: 2 },
    { to: [0, 14], speed: 2, stop: true, radius: 0.3 },
    { rotate: 1 },
    // The rail track, then the ferry.
    { to: [2, 14], speed: 2 },
    { to: [14.5, 14], speed: 3 },
    { to: [19, 14], speed: 2, stop: true, radius: 0.3 },
    { waitPhase: 0.9, period: 8 },
    { to: [21.5, 14], speed: 2, radius: 0.4 },
    { ride: { from: [21.5, 14], to: [29.5, 14], period: 8 }, untilPhase: 0.5 },
    { to: [33, 14], speed: 2 },
    // Paper, up the updraft, then over the gusty strip in a lull.
    { to: [34, 14], speed: 2, stop: true, radius: 0.3 },
    { rotate: -1 },
    { to: [34, 18.5], speed: 2, stop: true, radius: 0.3 },
    { riseAbove: 5.6, at: [34, 18.5] },
    { to: [34, 23], speed: 3 },
    { to: [34, 29.6], speed: 2, stop: true, radius: 0.2 },
    { waitPhase: 0.4, period: 4 },
    { to: [34, 40.5], speed: 5 },
    // Wood again, down the ramp and along the rails to the light.
    { to: [34, 45], speed: 2, stop: true, radius: 0.3 },
    { to: [34, 55], speed: 2.5 },
    { to: [34, 66.5], speed: 2.5 },
    { to: [34, 70], speed: 2, stop: true, radius: 0.3 },
  ],
  'level-9': [
    // Rock, down into the sump onto the plate that opens the sluice gate, and up out of it.
    { to: [2.5, 0], speed: 3, stop: true, radius: 0.4 },
    { to: [0, 5], speed: 2 },
    { to: [0, 10], speed: 2 },
    { to: [0, 17], speed: 2 },
    { to: [0, 26.5], speed: 2 },
    { to: [0, 30], speed: 2, stop: true, radius: 0.3 },
    // The rails.
    { to: [0, 36], speed: 2, stop: true, radius: 0.2 },
    { to: [0, 52.5], speed: 2 },
    { to: [0, 55], speed: 2, stop: true, radius: 0.3 },
    { rotate: 1 },
    // The culvert: under the barrier along its floor.
    { to: [3, 55], speed: 2 },
    { to: [8, 55], speed: 2 },
    { to: [19.5, 55], speed: 2 },
    { to: [24.5, 55], speed: 2, stop: true, radius: 0.3 },
    // The ferry to the goal.
    { waitPhase: 0.9, period: 8 },
    { to: [27, 55], speed: 2, radius: 0.4 },
    // Rock is slow to roll off: it leaves as the ferry slows, before the ferry turns back.
    { ride: { from: [27, 55], to: [35, 55], period: 8 }, untilPhase: 0.42 },
    { to: [38.5, 55], speed: 3 },
    { to: [40, 55], speed: 2, stop: true, radius: 0.3 },
  ],
  'level-10': [
    // The ball arrives as rock: wood pushes the crate into the ditch and rolls across on it afloat.
    { to: [2.8, 3], speed: 3, stop: true, radius: 0.4 },
    { to: [0, 4.6], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 16], speed: 3 },
    // Paper, the only ball the footbridge carries, over it in a lull of the crosswind.
    { to: [0, 21], speed: 2 },
    { to: [0, 26], speed: 2, stop: true, radius: 0.2 },
    { waitPhase: 0.4, period: 4 },
    { to: [0, 34], speed: 5 },
    { to: [0, 38], speed: 3 },
    // Up the updraft to the terrace.
    { to: [0, 45.8], speed: 2, stop: true, radius: 0.3 },
    { riseAbove: 5.5, at: [0, 45.8] },
    { to: [0, 50], speed: 3 },
    // The sweepers: set off as each leaves the path, to pass behind it.
    { to: [0, 57.2], speed: 2, stop: true, radius: 0.2 },
    { waitPhase: 0.25, period: 4 },
    { to: [0, 65.2], speed: 4, stop: true, radius: 0.3 },
    { waitPhase: 0.25, period: 5 },
    // Along the rail track, then down on the lift to the goal lawn.
    { to: [0, 73], speed: 3 },
    { to: [0, 77], speed: 3 },
    { to: [0, 89.5], speed: 3 },
    { to: [0, 94.5], speed: 2, stop: true, radius: 0.3 },
    { waitPhase: 0.97, period: 8 },
    { to: [0, 97.8], speed: 2, radius: 0.3 },
    { ride: { from: [0, 97.8], to: [0, 97.8], period: 8 }, untilPhase: 0.5 },
    { to: [0, 104.5], speed: 3, stop: true, radius: 0.3 },
  ],
  'level-11': [
    // Wood across the floating deck (rock would push it under).
    { to: [0, -2.5], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 1], speed: 2 },
    { to: [0, 10.5], speed: 2 },
    { to: [0, 14], speed: 2 },
    // Rock on the weighbridge's plate opens the gate.
    { to: [-1.2, 18], speed: 2, stop: true, radius: 0.4 },
    { to: [1.2, 21.5], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 25], speed: 2 },
    { to: [0, 30], speed: 2 },
    // Rubber up the springboard onto the terrace, then wood to stop the bouncing.
    { to: [0, 32], speed: 2, stop: true, radius: 0.3 },
    { to: [0, 36.5], speed: 2, stop: true, radius: 0.3 },
    { riseAbove: 4.5, at: [0, 36.5] },
    { to: [0, 41], speed: 2 },
    { to: [0, 43], speed: 2, stop: true, radius: 0.3 },
    // The rails, then the ferry to the goal.
    { to: [0, 51], speed: 2 },
    { to: [0, 66], speed: 2 },
    { to: [0, 71], speed: 2, stop: true, radius: 0.3 },
    { waitPhase: 0.9, period: 8 },
    { to: [0, 73.5], speed: 2, radius: 0.4 },
    { ride: { from: [0, 73.5], to: [0, 81.5], period: 8 }, untilPhase: 0.5 },
    { to: [0, 85], speed: 2 },
    { to: [0, 87], speed: 2, stop: true, radius: 0.3 },
  ],
  'level-4': [
    { to: [0, 22], speed: 4, stop: true, radius: 0.3 },
    { riseAbove: 7, at: [0, 22] },
    { to: [0, 30], speed: 3 },
    // Over the moat on the floating bridge along its right side, dry, rather than afloat in it.
    { to: [2.1, 37], speed: 3 },
    { to: [2.1, 54.5], speed: 3 },
    { to: [0, 60], speed: 3 },
    { to: [0, 70], speed: 3 },
    { to: [0, 73], speed: 2, stop: true, radius: 0.3 },
    { waitPhase: 0.95, period: 6 },
    { to: [0, 76], speed: 3, radius: 0.5 },
    { ride: { from: [0, 76], to: [0, 82], period: 6 }, untilPhase: 0.5 },
    { to: [0, 86], speed: 3 },
    { to: [0, 90], speed: 3, stop: true, radius: 0.3 },
    { riseAbove: 12, at: [0, 90] },
    { to: [0, 98], speed: 3, stop: true, radius: 0.3 },
  ],
};
