// Microphone recording: MediaRecorder (webm/opus in Chromium), decoded with Web Audio and written
// as 16-bit mono WAV at 16 kHz, since the service decodes WAV/FLAC/OGG/MP3 (libsndfile), not webm.

const WAV_RATE = 16000;

/** A mono 16-bit PCM WAV Blob from Float32 samples. */
export function encodeWav(samples, rate) {
  const buffer = new ArrayBuffer(44 + samples.length * 2);
  const view = new DataView(buffer);
  const text = (offset, s) => { for (let i = 0; i < s.length; i++) view.setUint8(offset + i, s.charCodeAt(i)); };
  text(0, "RIFF");
  view.setUint32(4, 36 + samples.length * 2, true);
  text(8, "WAVE");
  text(12, "fmt ");
  view.setUint32(16, 16, true);
  view.setUint16(20, 1, true); // PCM
  view.setUint16(22, 1, true); // mono
  view.setUint32(24, rate, true);
  view.setUint32(28, rate * 2, true);
  view.setUint16(32, 2, true);
  view.setUint16(34, 16, true);
  text(36, "data");
  view.setUint32(40, samples.length * 2, true);
  for (let i = 0; i < samples.length; i++) {
    const s = Math.max(-1, Math.min(1, samples[i]));
    view.setInt16(44 + i * 2, s < 0 ? s * 0x8000 : s * 0x7fff, true);
  }
  return new Blob([buffer], { type: "audio/wav" });
}

/** Any audio Blob the browser can decode -> a 16 kHz mono WAV Blob. */
export async function toWav(blob) {
  const data = await blob.arrayBuffer();
  const context = new AudioContext();
  let decoded;
  try {
    decoded = await context.decodeAudioData(data);
  } finally {
    context.close();
  }
  const length = Math.max(1, Math.ceil(decoded.duration * WAV_RATE));
  const offline = new OfflineAudioContext(1, length, WAV_RATE); // mixes down and resamples
  const source = offline.createBufferSource();
  source.buffer = decoded;
  source.connect(offline.destination);
  source.start();
  const rendered = await offline.startRendering();
  return encodeWav(rendered.getChannelData(0), WAV_RATE);
}

export class Recorder {
  constructor() {
    this.recorder = null;
    this.chunks = [];
  }

  get recording() {
    return this.recorder !== null && this.recorder.state === "recording";
  }

  async start() {
    if (!navigator.mediaDevices || !window.MediaRecorder) throw new Error("this browser cannot record audio");
    const stream = await navigator.mediaDevices.getUserMedia({ audio: true });
    this.chunks = [];
    this.recorder = new MediaRecorder(stream);
    this.recorder.addEventListener("dataavailable", (e) => { if (e.data.size) this.chunks.push(e.data); });
    this.recorder.start();
  }

  /** Stop and answer the recording as a WAV Blob. */
  stop() {
    return new Promise((resolve, reject) => {
      const recorder = this.recorder;
      recorder.addEventListener("stop", () => {
        recorder.stream.getTracks().forEach((t) => t.stop());
        this.recorder = null;
        toWav(new Blob(this.chunks, { type: recorder.mimeType })).then(resolve, reject);
      }, { once: true });
      recorder.stop();
    });
  }
}
