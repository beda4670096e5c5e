export * from './saveData';
