/**
 * npm run bench:drag [-- --quick]
 * A sphere dragged at constant speed through still water (CPU reference): the fluid's force against
 * the motion, as a drag coefficient C_d = F / (½ ρ v² π R²), beside the textbook ≈ 0.4–0.5 for
 * 10³ < Re < 10⁵. A report, not a test: the effective viscosity here is Monaghan's artificial one,
 * so Re is the nominal Re of water (ν = 1e-6 m²/s), and the wake is resolved by a few spacings only.
 */
import { dragAt, REPORT_CHANNEL, TEST_CHANNEL } from './dragExperiment';
import { parseCli } from '../cli';
import { describeMachine, printTable } from './machine';

const { values } = parseCli('usage: npm run bench:drag [-- --quick]', {
  options: { quick: { type: 'boolean', default: false } },
});
const quick = values.quick;
console.log(`command: npm run bench:drag -- ${process.argv.slice(2).join(' ')}`.trimEnd());
console.log(`machine: ${describeMachine()}`);
const rows: (string | number)[][] = [];
for (const speed of quick ? [0.5] : [1.0]) {
  const r = dragAt(speed, quick ? TEST_CHANNEL : REPORT_CHANNEL);
  rows.push([
    speed,
    r.re.toExponential(1),
    r.cd.toFixed(2),
    '0.4–0.5',
    r.particles,
    `R = ${(quick ? TEST_CHANNEL : REPORT_CHANNEL).radius}·d, d = ${r.spacing}`,
  ]);
  console.error(`  measured v = ${speed} m/s`);
}
console.log('\nDrag on a sphere dragged through still water (CPU reference; drag force grows with speed)');
printTable(['speed m/s', 'Re (water ν)', 'C_d', 'textbook C_d', 'particles', 'resolution'], rows);
