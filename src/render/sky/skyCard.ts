import { mulberry32 } from '../../core/random';
import { daylightAt } from './daylight';
import type { Rgb } from './preetham';

/**
 * A level's sky as a card for the level select, from the same model the level's sky is drawn
 * with (no rendering): the zenith, horizon and haze colours top to bottom, the sun (or at night
 * the moon) where it stands seen looking south, and the stars showing. Pure numbers; the menu
 * turns them into CSS.
 */
export interface SkyCard {
  /** Top to bottom: zenith, horizon, haze (display colours 0..1). */
  bands: [Rgb, Rgb, Rgb];
  /** The sun or the moon: across the card (0 east, left; 1 west, right) and down it (0 top). */
  body: { kind: 'sun' | 'moon'; x: number; y: number; color: Rgb } | null;
  /** Where stars show, across and down the card's sky (empty by day). */
  stars: { x: number; y: number }[];
}

/** Star dots on a card at full night. */
const CARD_STARS = 14;

export function skyCard(hour: number): SkyCard {
  const day = daylightAt(hour);
  const place = (direction: readonly number[], elevation: number) => ({
    x: Math.min(0.92, Math.max(0.08, 0.5 - 0.45 * direction[0])),
    y: Math.min(0.8, Math.max(0.12, 0.75 - (0.65 * elevation) / 60)),
  });
  let body: SkyCard['body'] = null;
  if (day.sunElevation > 0)
    body = { kind: 'sun', ...place(day.sunDirection, day.sunElevation), color: day.sunColor };
  else if (day.moonElevation > 0 && day.night > 0.05)
    body = { kind: 'moon', ...place(day.moonDirection, day.moonElevation), color: [0.95, 0.95, 0.9] };
  // The same dots every night (seeded), as many as the starlight shows.
  const random = mulberry32(7);
  const stars = Array.from({ length: CARD_STARS }, () => ({ x: random(), y: random() * 0.6 })).slice(
    0,
    Math.round(CARD_STARS * day.stars),
  );
  return { bands: [day.zenith, day.horizon, day.haze], body, stars };
}
