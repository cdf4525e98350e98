// Live: the microphone streamed to the service's WebSocket /v1/models/{model}/live as 32-bit float PCM
// at the audio context's rate (the service resamples), frames back as soon as their lookahead is in.

/** The answer of a live stream that failed: the service's {error, detail, field, status}. */
export class LiveError extends Error {
  constructor(body) {
    super(body.detail || body.error);
    this.body = body;
  }

  describe() {
    const where = this.body.field ? ` (field: ${this.body.field})` : "";
    return `The live stream stopped: ${this.message}${where}\n[${this.body.status || ""} ${this.body.error}]`;
  }
}

export class LiveSession {
  /**
   * model: a name or "default"; start: {seed, lookahead_seconds, ...} for the start message;
   * on: {header(message), frames(startFrame, samples [N][t][J][4]), end(message), error(LiveError)}.
   */
  constructor(model, start, on) {
    this.model = model;
    this.start = start;
    this.on = on;
    this.frames = 0; // frames of sample 0 received
    this.ended = new Promise((resolve) => { this.resolveEnded = resolve; });
  }

  async open() {
    this.stream = await navigator.mediaDevices.getUserMedia({ audio: true });
    this.context = new AudioContext();
    const source = this.context.createMediaStreamSource(this.stream);
    // ScriptProcessor: deprecated, but one file with no worklet module to bundle; 2048 samples is
    // ~43 ms at 48 kHz, well inside the lookahead
    this.processor = this.context.createScriptProcessor(2048, 1, 1);
    const scheme = location.protocol === "https:" ? "wss" : "ws";
    this.socket = new WebSocket(`${scheme}://${location.host}/v1/models/${encodeURIComponent(this.model)}/live`);
    this.socket.binaryType = "arraybuffer";
    this.socket.addEventListener("open", () => {
      this.socket.send(JSON.stringify({ type: "start", encoding: "pcm_f32le", sample_rate: this.context.sampleRate,
                                        ...this.start }));
      this.processor.addEventListener("audioprocess", (event) => {
        if (this.socket.readyState === WebSocket.OPEN && !this.stopping) {
          this.socket.send(new Float32Array(event.inputBuffer.getChannelData(0)).buffer);
        }
      });
    });
    this.socket.addEventListener("message", (event) => this.receive(JSON.parse(event.data)));
    this.socket.addEventListener("close", () => this.resolveEnded());
    source.connect(this.processor);
    this.processor.connect(this.context.destination); // silent: a processor runs only when connected
  }

  receive(message) {
    if (message.type === "header") this.on.header(message);
    else if (message.type === "frames") {
      this.frames += message.samples[0].length;
      this.on.frames(message.start_frame, message.samples);
    } else if (message.type === "end") this.on.end(message);
    else if (message.type === "error") this.on.error(new LiveError(message));
  }

  /** Stop the microphone, send the end, and wait for the last frames. */
  async stop() {
    this.stopping = true;
    if (this.socket.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify({ type: "end" }));
    this.processor.disconnect();
    this.stream.getTracks().forEach((track) => track.stop());
    await this.ended;
    await this.context.close();
  }
}
