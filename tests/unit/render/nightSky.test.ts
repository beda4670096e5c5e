import { describe, expect, it } from 'vitest';
import { daylightAt, sunDirectionAt, SUNRISE, SUNSET } from '../../../src/render/sky/daylight';
import {
  afterglow,
  CELESTIAL_POLE,
  moonDirectionAt,
  moonPixels,
  nightSkyColor,
  starField,
  type NightState,
} from '../../../src/render/sky/night';
import { skyColor, type Rgb } from '../../../src/render/sky/preetham';
import { DAY_SCHEDULE } from '../../../testing/daySchedule';
import { skyCard } from '../../../src/render/sky/skyCard';

const luma = (c: Rgb) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

function stateAt(hour: number): NightState {
  const d = daylightAt(hour);
  return {
    sunDirection: d.sunDirection,
    sunElevation: d.sunElevation,
    moonDirection: d.moonDirection,
    moonElevation: d.moonElevation,
    sky: d.sky,
  };
}

/** Directions all over the upper sky. */
const UP_DIRECTIONS: [number, number, number][] = [];
for (let el = 2; el <= 90; el += 11)
  for (let az = 0; az < 360; az += 30) {
    const e = (el * Math.PI) / 180;
    const a = (az * Math.PI) / 180;
    UP_DIRECTIONS.push([Math.cos(e) * Math.cos(a), Math.sin(e), Math.cos(e) * Math.sin(a)]);
  }

describe('the night sky (night.ts): nothing by day, the dusk fading, moon and stars at night', () => {
  it('adds nothing while the sun is up: the daytime levels keep their sky and their sunlight', () => {
    for (let h = SUNRISE + 0.25; h < SUNSET; h += 0.25) {
      const state = stateAt(h);
      for (const d of UP_DIRECTIONS) expect(nightSkyColor(d, state)).toEqual([0, 0, 0]);
      const day = daylightAt(h);
      expect(day.night).toBe(0);
      expect(day.stars).toBe(0);
      expect(starField(h, day.sunElevation).shown).toBe(0);
      expect(day.light).toEqual({
        direction: day.sunDirection,
        color: day.sunColor,
        intensity: day.sunIntensity,
      });
    }
  });

  it('the afterglow fades steadily as the sun sinks, and is gone by astronomical night', () => {
    let previous = Infinity;
    for (let el = -2.3; el >= -18; el -= 0.5) {
      const g = afterglow(el);
      expect(g).toBeLessThan(previous);
      previous = g;
    }
    expect(afterglow(-18)).toBeLessThan(0.01);
    expect(afterglow(0.5)).toBe(0);
  });

  it('the moon rises in the east at sunset, is highest after midnight, sets in the west at dawn, and is down by day', () => {
    expect(moonDirectionAt(SUNSET).elevation).toBeCloseTo(0, 6);
    expect(moonDirectionAt(21).direction[0]).toBeGreaterThan(0.5);
    expect(moonDirectionAt(5).direction[0]).toBeLessThan(-0.5);
    expect(moonDirectionAt(1).elevation).toBeGreaterThan(moonDirectionAt(23).elevation);
    for (let h = SUNRISE + 0.5; h < SUNSET; h += 0.5) expect(moonDirectionAt(h).elevation).toBeLessThan(0);
    expect(Math.hypot(...moonDirectionAt(23).direction)).toBeCloseTo(1, 9);
  });

  it('more stars show the deeper the night; they turn about the pole by 15° an hour', () => {
    const counts = [-4, -7, -10, -13, -16].map((el) => starField(23, el).shown);
    expect(counts[0]).toBe(0);
    for (let i = 1; i < counts.length; i++) expect(counts[i]).toBeGreaterThanOrEqual(counts[i - 1]);
    expect(counts[4]).toBeGreaterThan(300);
    // The same star an hour apart: its angle about the pole is 15°, its distance from the pole unchanged.
    const a = starField(22, -20).directions;
    const b = starField(23, -20).directions;
    const p = CELESTIAL_POLE;
    const star = (f: Float32Array, i: number) => [f[i * 3], f[i * 3 + 1], f[i * 3 + 2]];
    for (const i of [3, 40, 200]) {
      const u = star(a, i);
      const v = star(b, i);
      const onPole = (w: number[]) => w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
      expect(onPole(v)).toBeCloseTo(onPole(u), 5);
      const flat = (w: number[]) => w.map((c, k) => c - onPole(w) * p[k]);
      const fu = flat(u);
      const fv = flat(v);
      const cos = (fu[0] * fv[0] + fu[1] * fv[1] + fu[2] * fv[2]) / (Math.hypot(...fu) * Math.hypot(...fv));
      expect((Math.acos(Math.min(1, cos)) * 180) / Math.PI).toBeCloseTo(15, 2);
    }
  });

  it("level 12's night is far darker than level 1's morning, its sun below the horizon, its moon and stars up", () => {
    const first = DAY_SCHEDULE[0];
    const last = DAY_SCHEDULE[DAY_SCHEDULE.length - 1];
    const morning = daylightAt(first);
    const night = daylightAt(last);
    expect(night.sunElevation).toBeLessThan(-12);
    expect(night.moonElevation).toBeGreaterThan(20);
    expect(night.night).toBeGreaterThan(0.99);
    expect(starField(last, night.sunElevation).shown).toBeGreaterThan(300);
    // What the player sees of the sky: SkyMaterial's plus the night layer's (by day the latter is black).
    const seen = (hour: number, d: [number, number, number]) => {
      const day = daylightAt(hour);
      const a = skyColor(d, day.sunDirection, day.sky, 0.15);
      const b = nightSkyColor(d, stateAt(hour));
      return [a[0] + b[0], a[1] + b[1], a[2] + b[2]] as Rgb;
    };
    const mean = (hour: number) =>
      UP_DIRECTIONS.reduce((s, d) => s + luma(seen(hour, d)), 0) / UP_DIRECTIONS.length;
    console.log(
      `mean sky luma: level 1 (${first} h) ${mean(first).toFixed(3)}, level 12 (${last} h) ${mean(last).toFixed(3)}`,
    );
    expect(mean(last)).toBeLessThan(0.2 * mean(first));
    // The light follows: the moon lights the course, dimmer and bluer than the morning sun; the fog is dark.
    expect(night.light.direction).toEqual(night.moonDirection);
    expect(night.light.intensity).toBeLessThan(0.6 * morning.light.intensity);
    expect(night.light.color[2]).toBeGreaterThan(night.light.color[0]);
    expect(luma(night.haze)).toBeLessThan(0.25 * luma(morning.haze));
    expect(night.ambientIntensity).toBeLessThan(morning.ambientIntensity);
  });

  it('the schedule runs from morning to night in order, each hour further into the evening after level 4', () => {
    expect(DAY_SCHEDULE).toHaveLength(12);
    for (let i = 1; i < DAY_SCHEDULE.length; i++)
      expect(DAY_SCHEDULE[i]).toBeGreaterThan(DAY_SCHEDULE[i - 1]);
    for (let i = 5; i < DAY_SCHEDULE.length; i++)
      expect(sunDirectionAt(DAY_SCHEDULE[i]).elevation).toBeLessThan(
        sunDirectionAt(DAY_SCHEDULE[i - 1]).elevation,
      );
  });

  it("the moon's disc is opaque inside, clear outside, and not flat", () => {
    const size = 32;
    const px = moonPixels(size);
    expect(px[(16 * size + 16) * 4 + 3]).toBe(255);
    expect(px[3]).toBe(0);
    const inside = [];
    for (let x = 8; x < 24; x++) inside.push(px[(16 * size + x) * 4]);
    expect(Math.max(...inside) - Math.min(...inside)).toBeGreaterThan(20);
  });

  it("the level select's sky cards: the sun by day, the moon and stars at night, and no two of the twelve alike", () => {
    const cards = DAY_SCHEDULE.map(skyCard);
    expect(cards[0].body?.kind).toBe('sun');
    expect(cards[0].stars).toHaveLength(0);
    expect(cards[11].body?.kind).toBe('moon');
    expect(cards[11].stars.length).toBeGreaterThan(10);
    // The morning's sun stands in the east (left), low; the card's night sky is dark.
    expect(cards[0].body!.x).toBeLessThan(0.5);
    expect(luma(cards[11].bands[0])).toBeLessThan(0.2 * luma(cards[0].bands[0]));
    // Two cards differ by their largest band-colour change, how far the sun or moon moved (in card
    // widths), or the share of the 14 stars: at least 0.04, about 10 of 255 in one channel.
    type Card = ReturnType<typeof skyCard>;
    const difference = (a: Card, b: Card) => {
      let d = 0;
      for (let k = 0; k < 3; k++)
        for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a.bands[k][c] - b.bands[k][c]));
      const moved =
        a.body && b.body ? Math.hypot(a.body.x - b.body.x, a.body.y - b.body.y) : a.body || b.body ? 1 : 0;
      return Math.max(d, moved, Math.abs(a.stars.length - b.stars.length) / 14);
    };
    for (let i = 0; i < cards.length; i++)
      for (let j = i + 1; j < cards.length; j++)
        expect(difference(cards[i], cards[j]), `levels ${i + 1} and ${j + 1}`).toBeGreaterThan(0.04);
  });
});
