// The replay payload (common/replay/replay_file.h): u32 little-endian length of a JSON header,
// the header, padding to a multiple of 4, then float32 frames of header.stride values each.
export function parsePayload(buffer) {
  const view = new DataView(buffer);
  if (buffer.byteLength < 4) throw new Error('replay payload too short');
  const length = view.getUint32(0, true);
  if (4 + length > buffer.byteLength) throw new Error('replay payload header runs past its end');
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, length)));
  const start = Math.ceil((4 + length) / 4) * 4;
  const frames = new Float32Array(buffer, start, (buffer.byteLength - start) / 4);
  if (header.stride <= 0 || frames.length % header.stride !== 0) throw new Error('replay frames do not match the header');
  return { header, frames, count: frames.length / header.stride };
}

export function decodeBase64(text) {
  const binary = atob(text.trim());
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}
