/**
 * Tone.js prints a banner to the console when it is first imported unless this flag is set.
 * Imported before 'tone' by every module of ours that uses it (module order is import order).
 */
(globalThis as { TONE_SILENCE_LOGGING?: boolean }).TONE_SILENCE_LOGGING = true;

export {};
