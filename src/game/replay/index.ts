export * from './replayFormat';
