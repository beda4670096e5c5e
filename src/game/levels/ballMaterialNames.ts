/**
 * The ball materials a level can name (its start ball, switchers). The level format owns the
 * names; rules/materials.ts gives each its physics and look.
 */
export type BallMaterialName = 'wood' | 'rock' | 'paper' | 'rubber';

export const BALL_MATERIAL_NAMES: readonly BallMaterialName[] = ['wood', 'rock', 'paper', 'rubber'];
