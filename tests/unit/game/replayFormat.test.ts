import { describe, expect, it } from 'vitest';
import {
  DriftMeter,
  ReplayPlayer,
  ReplayRecorder,
  STATE_STRIDE,
  parseReplay,
  recordedState,
  quantizeAxis,
} from '../../../src/game/replay/replayFormat';
import type { InputFrame } from '../../../src/core/input';

describe('replay format', () => {
  it('run-length encodes per-tick inputs keyed by tick and plays them back exactly', () => {
    const inputs: InputFrame[] = [];
    for (let t = 0; t < 500; t++) {
      inputs.push({
        moveX: quantizeAxis(Math.sin(t / 40)),
        moveY: t < 250 ? 1 : 0,
        rotateView: t === 100 ? 1 : t === 300 ? -1 : 0,
        raiseView: t > 400,
        restart: t === 450,
      });
    }
    const recorder = new ReplayRecorder();
    inputs.forEach((i) => recorder.record(i));
    const replay = parseReplay(JSON.stringify(recorder.finish('level-1')));
    expect(replay).toMatchObject({
      format: 'eoe-replay',
      version: 2,
      water: 'analytic',
      levelId: 'level-1',
      tickRate: 120,
      ticks: 500,
    });
    expect(replay.segments[0][0]).toBe(0);
    expect(replay.segments.length).toBeLessThan(500);
    const player = new ReplayPlayer(replay);
    const out: InputFrame[] = [];
    while (!player.done) out.push(player.next());
    expect(out).toEqual(inputs);
  });

  it('a constant input is one segment', () => {
    const recorder = new ReplayRecorder();
    for (let t = 0; t < 100; t++)
      recorder.record({ moveX: 0, moveY: 1, rotateView: 0, raiseView: false, restart: false });
    expect(recorder.finish('x').segments).toEqual([[0, 0, 1, 0, 0, 0]]);
  });

  it('rejects a replay of another version, naming the field', () => {
    expect(() => parseReplay({ format: 'eoe-replay', version: 3 })).toThrow(/version/);
  });

  it('keeps the water quality a fluid replay was recorded at, and names a quality it does not know', () => {
    const recorder = new ReplayRecorder();
    recorder.record({ moveX: 0, moveY: 1, rotateView: 0, raiseView: false, restart: false });
    const sph = recorder.finish('x', { water: 'cpu', waterQuality: 'medium' });
    expect(parseReplay(JSON.stringify(sph))).toMatchObject({ water: 'cpu', waterQuality: 'medium' });
    expect(() => parseReplay({ ...sph, waterQuality: 'ultra' })).toThrow(/^replay: waterQuality: /);
  });

  it('version 1 files still load: no states, recorded on the analytic water', () => {
    const v1 = {
      format: 'eoe-replay',
      version: 1,
      levelId: 'level-1',
      tickRate: 120,
      ticks: 3,
      segments: [[0, 0, 1, 0, 0, 0]],
    };
    const replay = parseReplay(JSON.stringify(v1));
    expect(replay).toMatchObject({ version: 1, water: 'analytic' });
    expect(recordedState(replay, 0)).toBeNull();
  });

  it('records the ball after every tick (0.5 mm, 5e-5, 0.5 mm/s) and measures how far a playback drifts', () => {
    const recorder = new ReplayRecorder();
    const path = (t: number) => ({
      position: [0.001 * t, 0.5, 2 + 0.0123456 * t] as [number, number, number],
      orientation: [0, Math.sin(t / 100), 0, Math.cos(t / 100)] as [number, number, number, number],
      velocity: [0.12, 0, 1.4815] as [number, number, number],
    });
    for (let t = 0; t < 50; t++) {
      recorder.record({ moveX: 0, moveY: 1, rotateView: 0, raiseView: false, restart: false });
      recorder.recordState(path(t));
    }
    const replay = parseReplay(JSON.stringify(recorder.finish('x', { water: 'gpu' })));
    expect(replay.water).toBe('gpu');
    expect(replay.states).toHaveLength(50 * STATE_STRIDE);
    const back = recordedState(replay, 37)!;
    back.position.forEach((v, a) => expect(Math.abs(v - path(37).position[a])).toBeLessThanOrEqual(5e-4));
    back.orientation.forEach((v, a) =>
      expect(Math.abs(v - path(37).orientation[a])).toBeLessThanOrEqual(5e-5),
    );
    back.velocity.forEach((v, a) => expect(Math.abs(v - path(37).velocity[a])).toBeLessThanOrEqual(5e-4));
    // A playback that leaves the recorded path at tick 30 by 2 cm is reported there.
    const meter = new DriftMeter(replay, 0.01);
    for (let t = 0; t < 50; t++) {
      const p = path(t).position;
      meter.observe(t < 30 ? p : [p[0] + 0.02, p[1], p[2]]);
    }
    expect(meter.firstTickOver).toBe(30);
    expect(meter.maxError).toBeCloseTo(0.02, 3);
  });
});
