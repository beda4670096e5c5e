// Makes sure Debian's Chromium (and the Vulkan loader Dawn needs) is present before browser tests.
// As root it installs them with apt; otherwise it stops and says how.
import { existsSync } from 'node:fs';
import { execSync } from 'node:child_process';

const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const VULKAN = ['/usr/lib/x86_64-linux-gnu/libvulkan.so.1', '/usr/lib/aarch64-linux-gnu/libvulkan.so.1'];
const missing = [];
if (!existsSync(CHROMIUM)) missing.push('chromium');
if (!VULKAN.some((p) => existsSync(p))) missing.push('libvulkan1');

if (missing.length > 0) {
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  const cmd = `apt-get update && apt-get install -y ${missing.join(' ')}`;
  if (!isRoot) {
    console.error(`Missing ${missing.join(', ')}. Install with:  sudo ${cmd}`);
    process.exit(1);
  }
  console.error(`Installing ${missing.join(', ')} with apt…`);
  execSync(cmd, { stdio: 'inherit', env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } });
}
