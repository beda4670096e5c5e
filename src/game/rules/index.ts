export * from './vec';
export * from './materials';
export * from './events';
export * from './tickRate';
export * from './ballForces';
export * from './gameRules';
