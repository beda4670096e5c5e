/** Whether something on an on/off cycle (a nozzle, a fan) is on at `time` (s): always without a period. */
export function dutyCycleOn(time: number, period: number | null, duty: number): boolean {
  if (period === null) return true;
  const phase = time % period;
  return (phase < 0 ? phase + period : phase) / period < duty;
}
