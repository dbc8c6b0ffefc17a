// The style is applied: Prettier's for the JavaScript (.prettierrc.json) and clang-format's for the
// C++ (.clang-format), as `npm run format` leaves them.
import { format } from '../../scripts/format.mjs';

test('every JavaScript and C++ file is formatted (npm run format)', () => {
  expect(format({ check: true })).toEqual([]);
}, 120_000);
