import { describeArchimedes } from './archimedesCase';

describeArchimedes([500, 700]);
