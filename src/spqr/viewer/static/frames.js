// Frames fetched from the server in chunks, on demand, with a bounded cache: the page never
// holds a whole 20-minute match.
const CHUNK = 256;
const KEEP = 48;   // chunks kept by default (about 12 000 frames)

export class FrameStore {
  constructor(count, keep = KEEP) {
    this.count = count;
    this.keep = keep;
    this.chunks = new Map();    // chunk number -> array of frames
    this.loading = new Map();   // chunk number -> promise
  }

  // The frame if it is here; otherwise null, and it is being fetched.
  get(i) {
    if (i < 0 || i >= this.count) return null;
    const n = Math.floor(i / CHUNK);
    const chunk = this.chunks.get(n);
    if (chunk && i - n * CHUNK < chunk.length) {
      this.chunks.delete(n); this.chunks.set(n, chunk);   // most recently used last
      return chunk[i - n * CHUNK];
    }
    this.fetchChunk(n, Boolean(chunk));
    return null;
  }

  // Resolves with frame i (fetching its chunk if needed).
  async load(i) {
    const frame = this.get(i);
    if (frame) return frame;
    await this.loading.get(Math.floor(i / CHUNK));
    return this.get(i);
  }

  fetchChunk(n, stale) {
    if (this.loading.has(n)) return this.loading.get(n);
    const promise = fetch(`/api/frames?start=${n * CHUNK}&count=${CHUNK}`)
      .then((r) => r.json())
      .then((frames) => {
        if (stale) this.chunks.delete(n);
        this.chunks.set(n, frames);
        while (this.chunks.size > this.keep) this.chunks.delete(this.chunks.keys().next().value);
      })
      .finally(() => this.loading.delete(n));
    this.loading.set(n, promise);
    return promise;
  }

  // Live mode: the newest frame arrives with the news; keep it without a fetch.
  put(frame, index) {
    const n = Math.floor(index / CHUNK);
    const chunk = this.chunks.get(n) || [];
    if (chunk.length === index - n * CHUNK) { chunk.push(frame); this.chunks.set(n, chunk); }
  }
}
