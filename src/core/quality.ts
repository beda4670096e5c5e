/** The player's quality settings, each one of these: the water's resolution, the look's textures, shadows and sky. */
export const QUALITIES = ['low', 'medium', 'high'] as const;

export type Quality = (typeof QUALITIES)[number];

/**
 * The water's resolution as the player sets it: a preset, or `auto` (medium's spacing timed at a
 * level's start, then the finest that fits 4 ms a tick: game/water/autoQuality.ts).
 */
export const WATER_QUALITIES = [...QUALITIES, 'auto'] as const;

export type WaterQuality = (typeof WATER_QUALITIES)[number];
