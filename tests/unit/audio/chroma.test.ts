import { describe, expect, it } from 'vitest';
import { activePitchClasses, chromagram, lydianFits, peak, rms } from '../../browser/audioAnalysis';

// The music test's analysis checked on known signals, so a music failure is not an analysis bug.
describe('audio analysis (chroma from an FFT)', () => {
  const rate = 22050;
  const tone = (freqs: number[], seconds: number) => {
    const x = new Float32Array(Math.floor(rate * seconds));
    for (let i = 0; i < x.length; i++)
      for (const f of freqs) x[i] += (0.2 * Math.sin((2 * Math.PI * f * i) / rate)) / freqs.length;
    return x;
  };

  it('a C major triad (C4 E4 G4) gives exactly C, E and G', () => {
    const frames = chromagram(tone([261.63, 329.63, 392.0], 1.2), rate);
    expect(frames.length).toBe(3);
    for (const f of frames) expect(activePitchClasses(f, 0.15)).toEqual([0, 4, 7]);
  });

  it('Cmaj7#11 (C E G B D F#) fits C lydian only; C C# D fits none', () => {
    const frames = chromagram(tone([130.81, 164.81, 196.0, 246.94, 293.66, 369.99], 0.8), rate);
    expect(lydianFits(activePitchClasses(frames[0], 0.15))).toEqual([0]);
    expect(lydianFits([0, 1, 2])).toEqual([]);
  });

  it('rms and peak of a sine of amplitude 0.5: 0.354 and 0.5', () => {
    const x = new Float32Array(rate).map((_, i) => 0.5 * Math.sin((2 * Math.PI * 440 * i) / rate));
    expect(rms(x)).toBeCloseTo(0.5 / Math.SQRT2, 3);
    expect(peak(x)).toBeCloseTo(0.5, 3);
  });
});
