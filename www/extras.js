// What the page needs only when asked (a link made or opened, a file exported): bundled
// as app-extras.js and fetched on first use, not with the first view (scripts/bundle.mjs).
export { encodeState, decodeState } from './share.js';
export { download, residualCsv, coefficientJson } from './exports.js';
