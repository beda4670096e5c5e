/**
 * The hour of each of the twelve levels, level 1 first (docs/levels.md): one day from the morning to
 * the night. Levels 1–4 keep the hours they shipped with; 5–12 follow the sunset into the night,
 * half an hour or less apart, where the sky changes fastest (the afterglow fades, the stars come
 * out, the moon climbs). Tests check the shipped levels against it and render its skies.
 */
export const DAY_SCHEDULE: readonly number[] = [
  7.5, 10.5, 16, 19.5, 20, 20.4, 20.8, 21.2, 21.6, 22, 22.5, 23,
];
