// Playback: the audio element's clock drives the motion frame; play, pause, scrub and speed.

export class Player {
  /** controls: {play, scrub, clock, speed, frame}; onFrame(frameIndex, seconds) draws. */
  constructor(audio, controls, onFrame) {
    this.audio = audio;
    this.controls = controls;
    this.onFrame = onFrame;
    this.fps = 20;
    this.numFrames = 0;
    this.lastFrame = -1;
    this.scrubbing = false;
    controls.play.addEventListener("click", () => this.toggle());
    controls.speed.addEventListener("change", () => { audio.playbackRate = parseFloat(controls.speed.value); });
    controls.scrub.addEventListener("input", () => {
      this.scrubbing = true;
      this.seek(parseFloat(controls.scrub.value));
    });
    controls.scrub.addEventListener("change", () => { this.scrubbing = false; });
    for (const event of ["play", "pause", "ended", "seeked", "loadedmetadata", "timeupdate"]) {
      audio.addEventListener(event, () => this.update());
    }
    const tick = () => {
      if (!audio.paused) this.update();
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  load(src, fps, numFrames) {
    this.audio.pause();
    this.fps = fps;
    this.numFrames = numFrames;
    this.lastFrame = -1;
    this.audio.src = src;
    this.audio.playbackRate = parseFloat(this.controls.speed.value);
    this.update(true);
  }

  /** The motion's length, or the audio's when it is known and longer. */
  get duration() {
    const motion = this.numFrames / this.fps;
    const audio = this.audio.duration;
    return Number.isFinite(audio) && audio > 0 ? Math.max(audio, motion) : motion;
  }

  toggle() {
    if (this.audio.paused) {
      if (this.audio.ended || this.audio.currentTime >= this.duration) this.audio.currentTime = 0;
      this.audio.play().catch((error) => console.warn("audio could not play:", error));
    } else {
      this.audio.pause();
    }
  }

  seek(seconds) {
    this.audio.currentTime = Math.max(0, Math.min(seconds, this.duration));
    this.update(true);
  }

  update(force = false) {
    const time = this.audio.currentTime || 0;
    const frame = Math.max(0, Math.min(this.numFrames - 1, Math.floor(time * this.fps)));
    const { play, scrub, clock, frame: frameLabel } = this.controls;
    play.textContent = this.audio.paused ? "▶" : "❚❚";
    play.setAttribute("aria-label", this.audio.paused ? "play" : "pause");
    scrub.max = String(this.duration || 1);
    if (!this.scrubbing) scrub.value = String(time);
    clock.textContent = `${time.toFixed(2)} / ${this.duration.toFixed(2)} s`;
    frameLabel.textContent = `frame ${frame + 1} / ${this.numFrames}`;
    if (force || frame !== this.lastFrame) {
      this.lastFrame = frame;
      this.onFrame(frame, time);
    } else {
      this.onFrame(null, time); // the timeline's playhead moves between frames too
    }
  }
}
