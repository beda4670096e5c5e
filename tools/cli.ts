import { parseArgs, type ParseArgsConfig } from 'node:util';

/** A command line or input the user must fix: printed as `error: …`, exit code 2. */
export class UsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'UsageError';
  }
}

/** Prints `error: <message>` on stderr and exits 2. */
export function exitWithUsageError(message: string): never {
  process.stderr.write(`error: ${message}\n`);
  process.exit(2);
}

/** A UsageError is printed as `error: …` and exits 2; anything else is left to the caller. */
export function exitIfUsageError(e: unknown): void {
  if (e instanceof UsageError) exitWithUsageError(e.message);
}

/**
 * The tools' command lines, read by node:util's parseArgs in strict mode (`args` defaults to
 * the process's arguments). An unknown flag, a flag without its value or a positional where
 * none is allowed prints parseArgs' message and the usage on stderr and exits 2.
 */
export function parseCli<T extends Omit<ParseArgsConfig, 'strict'>>(
  usage: string,
  config: T,
): ReturnType<typeof parseArgs<T & { strict: true }>> {
  try {
    return parseArgs({ ...config, strict: true });
  } catch (e) {
    return exitWithUsageError(`${(e as Error).message}\n${usage}`);
  }
}
