/**
 * Looping playback of a frame sequence at its fps, with a play/pause button and a
 * scrubber (input type=range). Call update(dt) once per rendered frame.
 */
export class Playback {
  /**
   * @param {object} elements
   * @param {HTMLButtonElement} elements.button   Play/pause toggle.
   * @param {HTMLInputElement} elements.slider    Scrubber (type=range).
   * @param {HTMLElement} elements.label          Shows the time, e.g. "1.25 / 6.80 s".
   * @param {object} callbacks
   * @param {(frame: number) => void} callbacks.onFrame         A new frame is to be shown.
   * @param {(playing: boolean) => void} [callbacks.onPlayingChange]
   */
  constructor({ button, slider, label }, { onFrame, onPlayingChange = () => {} }) {
    this.button = button;
    this.slider = slider;
    this.label = label;
    this._onFrame = onFrame;
    this._onPlayingChange = onPlayingChange;

    this.frames = 0;
    this.fps = 60;
    this.playing = false;
    this.frame = 0;
    this._time = 0; // seconds into the motion

    button.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    // Dragging the scrubber pauses and shows the chosen frame (read first: pausing redraws
    // the scrubber at the frame being played).
    slider.addEventListener('input', () => {
      const frame = Number(slider.value);
      this.pause();
      this.seek(frame);
    });
    this._render();
  }

  /**
   * Switches to a new motion (paused at frame 0); frames = 0 disables the controls.
   * @param {number} frames
   * @param {number} fps
   */
  setMotion(frames, fps) {
    this.pause();
    this.frames = frames;
    this.fps = fps > 0 ? fps : 60;
    this.slider.max = String(Math.max(frames - 1, 0));
    this.seek(0);
  }

  play() {
    if (this.frames === 0 || this.playing) return;
    this.playing = true;
    this._render();
    this._onPlayingChange(true);
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    this._render();
    this._onPlayingChange(false);
  }

  /** Shows frame `frame` (clamped). @param {number} frame */
  seek(frame) {
    if (this.frames === 0) {
      this.frame = 0;
      this._time = 0;
      this._render();
      return;
    }
    this.frame = Math.min(Math.max(Math.round(frame), 0), this.frames - 1);
    this._time = this.frame / this.fps;
    this._onFrame(this.frame);
    this._render();
  }

  /** Advances the clock while playing; loops at the end. @param {number} dt seconds */
  update(dt) {
    if (!this.playing || this.frames === 0) return;
    const duration = this.frames / this.fps;
    this._time = (this._time + dt) % duration;
    const frame = Math.min(Math.floor(this._time * this.fps), this.frames - 1);
    if (frame !== this.frame) {
      this.frame = frame;
      this._onFrame(frame);
      this._render();
    }
  }

  _render() {
    const enabled = this.frames > 0;
    this.button.disabled = !enabled;
    this.slider.disabled = !enabled;
    this.button.textContent = this.playing ? 'Pause' : 'Play';
    this.button.setAttribute('aria-pressed', String(this.playing));
    this.slider.value = String(this.frame);
    const now = enabled ? this.frame / this.fps : 0;
    const total = enabled ? (this.frames - 1) / this.fps : 0; // time of the last frame
    this.label.textContent = `${now.toFixed(2)} / ${total.toFixed(2)} s`;
  }
}
