export * from './physicsWorld';
export * from './bodies';
