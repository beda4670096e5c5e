/** The player's quality settings, each one of these: the water's resolution, the look's textures, shadows and sky. */
export const QUALITIES = ['low', 'medium', 'high'] as const;

export type Quality = (typeof QUALITIES)[number];
