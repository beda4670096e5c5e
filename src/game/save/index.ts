export * from './saveData';
export * from './settingsPresets';
