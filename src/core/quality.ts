/** The player's quality setting: the water's resolution, the look's textures, shadows and sky. */
export type Quality = 'low' | 'medium' | 'high';

export const QUALITIES: readonly Quality[] = ['low', 'medium', 'high'];
