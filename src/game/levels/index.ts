export * from './levelSchema';
export * from './parseLevel';
