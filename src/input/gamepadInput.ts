import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { DeviceSourceManager } from '@babylonjs/core/DeviceInput/InputDevices/deviceSourceManager';
import { DeviceType } from '@babylonjs/core/DeviceInput/InputDevices/deviceEnums';

/** Input indices per pad family: shoulder buttons, left stick axes, and Start (pause). The south face button (0), east (1) and the D-pad (12/13) are the same on all. */
interface PadLayout {
  left: number;
  right: number;
  stickX: number;
  stickY: number;
  /** Right stick: a flick sideways turns the view, held up (or down, inverted) raises it. */
  rightX: number;
  rightY: number;
  start: number;
}
// Standard mapping: 17 buttons then the axes (Xbox); PlayStation and Switch pads add one button first.
const XBOX: PadLayout = { left: 4, right: 5, stickX: 17, stickY: 18, rightX: 19, rightY: 20, start: 9 };
const EXTRA_BUTTON: PadLayout = {
  left: 4,
  right: 5,
  stickX: 18,
  stickY: 19,
  rightX: 20,
  rightY: 21,
  start: 9,
};
const PADS: [DeviceType, PadLayout][] = [
  [DeviceType.Xbox, XBOX],
  [DeviceType.Generic, XBOX],
  [DeviceType.DualShock, EXTRA_BUTTON],
  [DeviceType.DualSense, EXTRA_BUTTON],
  [DeviceType.Switch, EXTRA_BUTTON],
];
const DEAD_ZONE = 0.15;
/** How far the right stick must go to count as a flick or a hold. */
const RIGHT_STICK_PRESS = 0.6;
const SOUTH = 0;
const EAST = 1;
const DPAD_UP = 12;
const DPAD_DOWN = 13;

export interface PadFrame {
  x: number;
  y: number;
  turn: -1 | 0 | 1;
  /** Right stick held up: look from above (down instead when the camera's Y is inverted). */
  raise: boolean;
  pause: boolean;
  /** Menu presses: D-pad up/down (-1/+1), south button confirms, east goes back. */
  menuMove: -1 | 0 | 1;
  confirm: boolean;
  back: boolean;
}
const IDLE: PadFrame = {
  x: 0,
  y: 0,
  turn: 0,
  raise: false,
  pause: false,
  menuMove: 0,
  confirm: false,
  back: false,
};

/**
 * Gamepads through Babylon's DeviceSourceManager: the left stick rolls, the
 * shoulder buttons or a right-stick flick turn the view (on press, not while
 * held), the right stick held up raises it, Start pauses.
 */
export class GamepadInput {
  private readonly manager: DeviceSourceManager;
  private wasPressed = new Set<string>();
  /** Settings: swap the right stick's up and down. */
  invertY = false;

  constructor(engine: AbstractEngine) {
    this.manager = new DeviceSourceManager(engine);
  }

  /** Polls the first connected pad; call once per frame. */
  poll(): PadFrame {
    for (const [type, layout] of PADS) {
      const pad = this.manager.getDeviceSource(type);
      if (!pad) continue;
      const read = (i: number) => pad.getInput(i as never) ?? 0;
      const held = new Set<string>();
      const buttons: [string, number][] = [
        ['left', layout.left],
        ['right', layout.right],
        ['start', layout.start],
        ['south', SOUTH],
        ['east', EAST],
        ['up', DPAD_UP],
        ['down', DPAD_DOWN],
      ];
      for (const [name, index] of buttons) if (read(index) > 0.5) held.add(name);
      const rightX = read(layout.rightX);
      if (rightX < -RIGHT_STICK_PRESS) held.add('flickLeft');
      if (rightX > RIGHT_STICK_PRESS) held.add('flickRight');
      const up = -read(layout.rightY) * (this.invertY ? -1 : 1); // stick up is negative
      // Presses, not holds: true only on the frame a button goes down.
      const pressed = (name: string) => held.has(name) && !this.wasPressed.has(name);
      const frame: PadFrame = {
        x: 0,
        y: 0,
        turn:
          pressed('left') || pressed('flickLeft') ? -1 : pressed('right') || pressed('flickRight') ? 1 : 0,
        raise: up > RIGHT_STICK_PRESS,
        pause: pressed('start'),
        menuMove: pressed('up') ? -1 : pressed('down') ? 1 : 0,
        confirm: pressed('south'),
        back: pressed('east'),
      };
      this.wasPressed = held;
      const x = read(layout.stickX);
      const y = -read(layout.stickY); // stick up is negative
      frame.x = Math.abs(x) < DEAD_ZONE ? 0 : x;
      frame.y = Math.abs(y) < DEAD_ZONE ? 0 : y;
      return frame;
    }
    return IDLE;
  }

  dispose(): void {
    this.manager.dispose();
  }
}
