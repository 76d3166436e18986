// What the page needs only when asked (a link made or opened, a file exported, the glossary
// and the printed method): bundled
// as app-extras.js and fetched on first use, not with the first view (scripts/bundle.mjs).
export { encodeState, decodeState } from './share.js';
export { download, residualCsv, coefficientJson } from './exports.js';
export { GLOSSARY, PRINT_METHOD } from './docs-text.js';
