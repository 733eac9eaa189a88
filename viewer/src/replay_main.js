// The entry of a self-contained replay file: the payload is in the page, base64-encoded.
import { createReplay } from './viewer.js';
import { decodeBase64, parsePayload } from './payload.js';
import { injectStyles } from './styles.js';

injectStyles();

const element = document.getElementById('replay-data');
const root = document.getElementById('replay');
const capture = new URLSearchParams(location.search).has('capture');
if (capture) document.body.classList.add('capture');
try {
  const replay = parsePayload(decodeBase64(element.textContent));
  window.bipedevoReplay = createReplay(root, replay, { manual: capture, plainGround: new URLSearchParams(location.search).has('plain') });
} catch (error) {
  root.textContent = `cannot show this replay: ${error.message}`;
  console.error(error);
}
