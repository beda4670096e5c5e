import { MATERIAL_VOICES, type BallCue, type RollingParams } from './ballSounds';
import { SeededRandom } from '../core/random';

/** How long the rolling sound holds its last level without a new update before it fades out, s. */
const ROLLING_HOLD = 0.25;

/**
 * The ball's sounds in Web Audio, from the cues of `BallSoundTracker`: a looping noise through a
 * band-pass (the material's colour) and a low-pass (the rumble) for rolling, filtered noise
 * bursts with a falling tone for impacts, and a sweeping noise wash with droplets for a splash.
 * Everything goes to `output` (the effects volume).
 */
export class BallVoice {
  private readonly noise: AudioBuffer;
  private readonly rollGain: GainNode;
  private readonly band: BiquadFilterNode;
  private readonly rumble: BiquadFilterNode;
  private readonly random = new SeededRandom(0xba11);

  constructor(
    private readonly ctx: BaseAudioContext,
    private readonly output: AudioNode,
  ) {
    this.noise = ctx.createBuffer(1, Math.floor(ctx.sampleRate * 2), ctx.sampleRate);
    const data = this.noise.getChannelData(0);
    for (let i = 0; i < data.length; i++) data[i] = this.random.next() * 2 - 1;

    const source = ctx.createBufferSource();
    source.buffer = this.noise;
    source.loop = true;
    this.band = ctx.createBiquadFilter();
    this.band.type = 'bandpass';
    this.rumble = ctx.createBiquadFilter();
    this.rumble.type = 'lowpass';
    this.rumble.frequency.value = 120;
    const rumbleGain = ctx.createGain();
    rumbleGain.gain.value = 0.6;
    this.rollGain = ctx.createGain();
    this.rollGain.gain.value = 0;
    source.connect(this.band).connect(this.rollGain);
    source.connect(this.rumble).connect(rumbleGain).connect(this.rollGain);
    this.rollGain.connect(output);
    source.start();
  }

  /** The rolling sound's target; without another call within 0.25 s it fades out (pause, level end). */
  roll(params: RollingParams): void {
    const now = this.ctx.currentTime;
    const g = this.rollGain.gain;
    g.cancelScheduledValues(now);
    g.setTargetAtTime(params.gain, now, 0.04);
    g.setTargetAtTime(0, now + ROLLING_HOLD, 0.08);
    this.band.frequency.setTargetAtTime(params.frequency, now, 0.05);
    this.band.Q.setTargetAtTime(params.q, now, 0.05);
    this.rumble.frequency.setTargetAtTime(Math.min(400, params.frequency * 0.4), now, 0.05);
  }

  play(cue: BallCue): void {
    if (cue.kind === 'impact') this.impact(cue.gain, cue.material);
    else this.splash(cue.gain);
  }

  private impact(level: number, material: keyof typeof MATERIAL_VOICES): void {
    const ctx = this.ctx;
    const voice = MATERIAL_VOICES[material];
    const t = ctx.currentTime + 0.005;
    const peak = 0.5 * level;
    // The knock: a burst of noise through a band at the material's pitch.
    this.noiseBurst(t, voice.impactDecay * 0.6, peak * 0.8, voice.impactHz * 2.5, 1.5);
    // The body: a tone that falls (rubber: rises, a boing).
    const osc = ctx.createOscillator();
    const gain = ctx.createGain();
    osc.type = material === 'rock' ? 'triangle' : 'sine';
    const f = voice.impactHz * (0.9 + 0.2 * this.random.next());
    osc.frequency.setValueAtTime(f, t);
    osc.frequency.exponentialRampToValueAtTime(
      material === 'rubber' ? f * 1.8 : f * 0.6,
      t + voice.impactDecay,
    );
    gain.gain.setValueAtTime(0, t);
    gain.gain.linearRampToValueAtTime(peak, t + 0.004);
    gain.gain.exponentialRampToValueAtTime(0.0001, t + voice.impactDecay);
    osc.connect(gain).connect(this.output);
    osc.start(t);
    osc.stop(t + voice.impactDecay + 0.02);
  }

  private splash(level: number): void {
    const ctx = this.ctx;
    const t = ctx.currentTime + 0.005;
    const length = 0.35 + 0.5 * level;
    const { filter } = this.noiseBurst(t, length, 0.45 * level, 2600, 0.8);
    filter.frequency.exponentialRampToValueAtTime(380, t + length);
    // Droplets: short high sine blips falling back after the wash.
    const drops = 2 + Math.round(4 * level);
    for (let i = 0; i < drops; i++) {
      const at = t + 0.08 + this.random.next() * length;
      const osc = ctx.createOscillator();
      const gain = ctx.createGain();
      const f = 900 + 1600 * this.random.next();
      osc.frequency.setValueAtTime(f, at);
      osc.frequency.exponentialRampToValueAtTime(f * 1.6, at + 0.05);
      gain.gain.setValueAtTime(0, at);
      gain.gain.linearRampToValueAtTime(0.08 * level, at + 0.005);
      gain.gain.exponentialRampToValueAtTime(0.0001, at + 0.07);
      osc.connect(gain).connect(this.output);
      osc.start(at);
      osc.stop(at + 0.08);
    }
  }

  private noiseBurst(t: number, seconds: number, peak: number, hz: number, q: number) {
    const ctx = this.ctx;
    const source = ctx.createBufferSource();
    source.buffer = this.noise;
    const filter = ctx.createBiquadFilter();
    filter.type = 'bandpass';
    filter.frequency.setValueAtTime(hz, t);
    filter.Q.value = q;
    const gain = ctx.createGain();
    gain.gain.setValueAtTime(0, t);
    gain.gain.linearRampToValueAtTime(peak, t + 0.005);
    gain.gain.exponentialRampToValueAtTime(0.0001, t + seconds);
    source.connect(filter).connect(gain).connect(this.output);
    source.start(t, this.random.next() * 1.5);
    source.stop(t + seconds + 0.02);
    return { filter };
  }
}
