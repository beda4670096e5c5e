export * from './replayFormat';
export * from './ghost';
