export * from './materials';
export * from './events';
export * from './ballForces';
export * from './gameRules';
