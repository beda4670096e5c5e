/**
 * The world's physical constants, given once: Havok's gravity and step, the SPH water's gravity and
 * rest density (poolScene passes both to every fluid scene), the analytic water, the sounds.
 */

/** m/s², pointing down (−y). */
export const GRAVITY = 9.81;

/** kg/m³. */
export const WATER_DENSITY = 1000;

/**
 * One fixed physics and rules step, 120 per second. MarbleBlast's web port
 * uses the same rate: at 120 Hz a ball at its top speed (≈ 9 m/s) moves
 * 7.5 cm per step, well under its 0.5 m radius, so thin rails and plank gaps
 * do not tunnel, and rolling contact stays smooth; yet a step costs little
 * enough in Havok that replays run many times faster than real time in Node.
 */
export const TICK_RATE = 120;
export const TICK_SECONDS = 1 / TICK_RATE;

/** kg/m³: dry air at sea level and 15 °C (the fans' drag). */
export const AIR_DENSITY = 1.225;
