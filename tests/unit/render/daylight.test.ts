import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { daylightAt, sunDirectionAt, SUNRISE, SUNSET } from '../../../src/render/sky/daylight';
import { skyColor, type Rgb } from '../../../src/render/sky/preetham';
import { DAY_SCHEDULE } from '../../../testing/daySchedule';

const levelHours = readdirSync('levels')
  .filter((f) => f.endsWith('.json'))
  .sort((a, b) => a.localeCompare(b, 'en', { numeric: true }))
  .map((f) => (JSON.parse(readFileSync(`levels/${f}`, 'utf8')) as { timeOfDay: number }).timeOfDay);

/** Warmth of a colour: red over blue. */
const warmth = (c: Rgb) => c[0] / Math.max(1e-6, c[2]);
const distance = (a: Rgb, b: Rgb) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('daylight: hour → sun, sky and light', () => {
  it('the sun is above the horizon through the day, below it at night, highest near midday', () => {
    for (let h = SUNRISE + 0.25; h < SUNSET; h += 0.25)
      expect(sunDirectionAt(h).elevation, `${h} h`).toBeGreaterThan(0);
    for (const h of [0, 2, 4, 22, 23.5]) expect(sunDirectionAt(h).elevation, `${h} h`).toBeLessThan(0);
    const noon = sunDirectionAt((SUNRISE + SUNSET) / 2).elevation;
    expect(noon).toBeGreaterThan(55);
    expect(noon).toBeGreaterThan(sunDirectionAt(8).elevation);
    // Unit vector, rising in the east (+x), setting in the west (−x).
    const d = sunDirectionAt(9).direction;
    expect(Math.hypot(...d)).toBeCloseTo(1, 6);
    expect(sunDirectionAt(7).direction[0]).toBeGreaterThan(0.5);
    expect(sunDirectionAt(19).direction[0]).toBeLessThan(-0.5);
  });

  it('sunlight is warmer and weaker at dusk than at midday (red/blue ratio, intensity)', () => {
    const noon = daylightAt(13);
    const dusk = daylightAt(19.5);
    console.log(
      `sun colour 13 h ${noon.sunColor.map((c) => c.toFixed(2))}, 19.5 h ${dusk.sunColor.map((c) => c.toFixed(2))}`,
    );
    expect(warmth(dusk.sunColor)).toBeGreaterThan(2 * warmth(noon.sunColor));
    expect(dusk.sunIntensity).toBeLessThan(noon.sunIntensity);
    expect(daylightAt(2).sunIntensity).toBeLessThan(0.1);
  });

  it('the sky model is blue overhead by day and dark at night', () => {
    const day = daylightAt(12);
    const zenith = skyColor([0, 1, 0], day.sunDirection, day.sky);
    expect(zenith[2]).toBeGreaterThan(zenith[0] + 0.1);
    const night = daylightAt(1);
    const dark = skyColor([0, 1, 0], night.sunDirection, night.sky);
    expect(Math.max(...dark)).toBeLessThan(0.05);
  });

  it("the shipped levels take the day's schedule in order: level 1 in the morning, level 4 at dusk", () => {
    expect(levelHours.length).toBeGreaterThanOrEqual(4);
    expect(levelHours).toEqual(DAY_SCHEDULE.slice(0, levelHours.length));
    expect(levelHours[0]).toBeGreaterThanOrEqual(SUNRISE);
    expect(levelHours[0]).toBeLessThan(10);
    expect(levelHours[3]).toBeGreaterThan(SUNSET - 1.5);
    expect(levelHours[3]).toBeLessThan(SUNSET);
  });

  it("every daytime level's haze (the fog colour) differs from every other's by at least 0.08 (RGB distance, 0..1)", () => {
    // After sunset the fog is dark by design; the night skies are told apart in the browser (night-sky.test.ts).
    const hazes = DAY_SCHEDULE.filter((h) => sunDirectionAt(h).elevation > 0).map((h) => daylightAt(h).haze);
    expect(hazes.length).toBeGreaterThanOrEqual(4);
    let least = Infinity;
    for (let i = 0; i < hazes.length; i++)
      for (let j = i + 1; j < hazes.length; j++) least = Math.min(least, distance(hazes[i], hazes[j]));
    console.log(`least haze distance between daytime levels: ${least.toFixed(3)}`);
    expect(least).toBeGreaterThan(0.08);
  });

  it('every value is finite and in range for every quarter hour', () => {
    for (let h = 0; h <= 24; h += 0.25) {
      const d = daylightAt(h);
      for (const c of [
        ...d.sunColor,
        ...d.haze,
        ...d.horizon,
        ...d.zenith,
        ...d.ambientSky,
        ...d.ambientGround,
        ...d.cloudColor,
      ]) {
        expect(Number.isFinite(c)).toBe(true);
        expect(c).toBeGreaterThanOrEqual(0);
        expect(c).toBeLessThanOrEqual(1);
      }
      expect(d.sunIntensity).toBeGreaterThan(0);
    }
  });
});
