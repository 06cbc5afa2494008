// Playback clock: advances simulated time with the wall clock times a speed
// factor and reports the frame to show. Seeking sets the frame directly, so
// scripted capture never depends on the wall clock.
import { frameAt } from "./analysis.js";

export class Player {
  /**
   * @param {Float64Array} time  simulated time of each frame
   * @param {(frame: number) => void} show
   * @param {(playing: boolean) => void} onState
   */
  constructor(time, show, onState) {
    this.time = time;
    this.show = show;
    this.onState = onState;
    this.frame = 0;
    this.simTime = time[0];
    this.speed = 1;
    this.loop = true;
    this.playing = false;
    this.last = null;
    this.tick = this.tick.bind(this);
  }

  seek(frame) {
    this.frame = Math.max(0, Math.min(this.time.length - 1, frame | 0));
    this.simTime = this.time[this.frame];
    this.show(this.frame);
  }

  play() {
    if (this.playing || this.time.length < 2) return;
    if (this.frame === this.time.length - 1) this.seek(0); // play again from the start
    this.playing = true;
    this.last = null;
    this.onState(true);
    requestAnimationFrame(this.tick);
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    this.onState(false);
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  tick(now) {
    if (!this.playing) return;
    if (this.last !== null) {
      // a stalled tab (hidden, debugger) resumes where it was rather than jumping
      const elapsed = Math.min(0.1, (now - this.last) / 1000);
      this.simTime += elapsed * this.speed;
    }
    this.last = now;
    const end = this.time[this.time.length - 1];
    if (this.simTime > end) {
      if (this.loop) {
        this.simTime = this.time[0];
      } else {
        this.simTime = end;
        this.playing = false;
        this.onState(false);
      }
    }
    const f = frameAt(this.time, this.simTime);
    if (f !== this.frame) {
      this.frame = f;
      this.show(f);
    }
    if (this.playing) requestAnimationFrame(this.tick);
  }
}
