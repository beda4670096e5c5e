/** A fresh seed for each play (the music never starts the same way twice). */
export function freshSeed(): number {
  if (typeof crypto !== 'undefined' && crypto.getRandomValues)
    return crypto.getRandomValues(new Uint32Array(1))[0];
  return Math.floor(Math.random() * 4294967296);
}
