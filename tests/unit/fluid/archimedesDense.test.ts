import { describeArchimedes } from './archimedesCase';

// 900 kg/m³ in a file of its own: see archimedesCase.ts.
describeArchimedes([900]);
