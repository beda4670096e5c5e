export * from './GameSimulation';
