import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import type { ElementOf } from '../../levels/levelSchema';
import { createBody } from '../../../physics/bodies';
import type { BuildContext, LevelEntity } from './levelEntity';
import { TICK_RATE } from '../../../core/constants';

const FRAME_TINT: [number, number, number] = [0.4, 0.43, 0.47];
const PAD_TINT: [number, number, number] = [0.86, 0.36, 0.16];
/** The plate's pop when it fires (visual only): how high and for how long. */
const POP_HEIGHT = 0.12;
const POP_SECONDS = 0.25;

export interface BouncePadEntity extends LevelEntity {
  /** The plate fired at `tick` (the simulation found the ball striking it): it pops up and back. */
  fired(tick: number): void;
}

/**
 * A bounce pad: a static steel frame (the collider, the pad's whole box) with a rubber plate on
 * top. The launch is the rules' (bouncePad.ts), applied by GameSimulation before the step; the
 * plate here only pops when it fires.
 */
export function buildBouncePad(el: ElementOf<'bouncePad'>, ctx: BuildContext): BouncePadEntity {
  const [w, h, d] = el.size;
  const frame = CreateBox('bouncePad', { width: w, height: h, depth: d }, ctx.scene);
  frame.position.set(...el.position);
  frame.material = ctx.looks.get(FRAME_TINT, 1, 0.3, 0, 'metal');
  createBody(ctx.world, frame, { motion: 'static', shape: { kind: 'box', size: [...el.size] } });
  frame.parent = ctx.root;
  const plate = CreateBox('bouncePad-plate', { width: w * 0.88, height: 0.04, depth: d * 0.88 }, ctx.scene);
  const rest = el.position[1] + h / 2 - 0.015;
  plate.position.set(el.position[0], rest, el.position[2]);
  plate.material = ctx.looks.get(PAD_TINT, 1, 0.15, 0.05, 'pad');
  plate.isPickable = false;
  plate.parent = ctx.root;
  let firedAt = -Infinity;
  return {
    fired: (tick) => {
      firedAt = tick;
    },
    beforeStep: (tick) => {
      const t = (tick - firedAt) / (TICK_RATE * POP_SECONDS);
      plate.position.y = rest + (t >= 0 && t < 1 ? POP_HEIGHT * Math.sin(Math.PI * t) : 0);
    },
    reset: () => {
      firedAt = -Infinity;
    },
    dispose: () => {
      frame.dispose();
      plate.dispose();
    },
  };
}
