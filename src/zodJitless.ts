import { config } from 'zod/v4';

/**
 * What `zod` means in the browser builds (vite.config.ts aliases the bare name here; Node keeps the
 * package as it is). Zod compiles fast parsers with `new Function` unless told not to, and probes
 * whether it may when the first object schema is built: the page's Content Security Policy (no
 * 'unsafe-eval') refuses that probe and reports a violation, even though Zod catches the error.
 * Every module importing `zod` imports this one, so the setting comes before any schema is built,
 * in the page, the fluid worker and fluid-check.html alike, whatever the chunks' order.
 */
config({ jitless: true });

export * from 'zod/v4';
