import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { DeviceSourceManager } from '@babylonjs/core/DeviceInput/InputDevices/deviceSourceManager';
import { DeviceType } from '@babylonjs/core/DeviceInput/InputDevices/deviceEnums';

/** Input indices per pad family: shoulder buttons, left stick axes, and Start (pause). */
interface PadLayout {
  left: number;
  right: number;
  stickX: number;
  stickY: number;
  start: number;
}
// Standard mapping: 17 buttons then the axes (Xbox); PlayStation and Switch pads add one button first.
const XBOX: PadLayout = { left: 4, right: 5, stickX: 17, stickY: 18, start: 9 };
const EXTRA_BUTTON: PadLayout = { left: 4, right: 5, stickX: 18, stickY: 19, start: 9 };
const PADS: [DeviceType, PadLayout][] = [
  [DeviceType.Xbox, XBOX],
  [DeviceType.Generic, XBOX],
  [DeviceType.DualShock, EXTRA_BUTTON],
  [DeviceType.DualSense, EXTRA_BUTTON],
  [DeviceType.Switch, EXTRA_BUTTON],
];
const DEAD_ZONE = 0.15;

/**
 * Gamepads through Babylon's DeviceSourceManager: the left stick rolls, the
 * shoulder buttons turn the view (on press, not while held), Start pauses.
 */
export class GamepadInput {
  private readonly manager: DeviceSourceManager;
  private wasPressed = { left: false, right: false, start: false };

  constructor(engine: AbstractEngine) {
    this.manager = new DeviceSourceManager(engine);
  }

  /** Polls the first connected pad; call once per frame. */
  poll(): { x: number; y: number; turn: -1 | 0 | 1; pause: boolean } {
    for (const [type, layout] of PADS) {
      const pad = this.manager.getDeviceSource(type);
      if (!pad) continue;
      const read = (i: number) => pad.getInput(i as never) ?? 0;
      const left = read(layout.left) > 0.5;
      const right = read(layout.right) > 0.5;
      const start = read(layout.start) > 0.5;
      const turn: -1 | 0 | 1 = left && !this.wasPressed.left ? -1 : right && !this.wasPressed.right ? 1 : 0;
      const pause = start && !this.wasPressed.start;
      this.wasPressed = { left, right, start };
      const x = read(layout.stickX);
      const y = -read(layout.stickY); // stick up is negative
      const deadX = Math.abs(x) < DEAD_ZONE ? 0 : x;
      const deadY = Math.abs(y) < DEAD_ZONE ? 0 : y;
      return { x: deadX, y: deadY, turn, pause };
    }
    return { x: 0, y: 0, turn: 0, pause: false };
  }

  dispose(): void {
    this.manager.dispose();
  }
}
