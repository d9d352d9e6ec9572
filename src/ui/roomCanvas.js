// Draws the room, its virtual speakers, image sources and the listener on a 2D canvas.
import { fitRoom, toCanvas, toRoom } from './viewTransform.js';

/** @typedef {import('../acoustics/types.js').RenderPlan} RenderPlan */
/** @typedef {import('../acoustics/types.js').Pose} Pose */

const COLORS = {
  room: '#3a3f47', wall: '#c8ccd2', grid: '#474d56', speaker: '#4fa3ff', array: '#ffb347',
  image: '#9aa4b1', listener: '#f2f2f2', nose: '#ff6b6b', label: '#e8e8e8',
};

/**
 * @typedef {object} CanvasModel
 * @property {{width:number, length:number, height:number}} room
 * @property {{name:string, position:{x:number,y:number,z:number}, facing:{x:number,y:number,z:number}, isArray:boolean}[]} speakers
 * @property {{x:number, y:number, gain:number}[]} images   image-source positions with their current gains
 * @property {Pose} pose
 * @property {number} [hover]  index of the hovered speaker
 */

export class RoomCanvas {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    /** @type {import('./viewTransform.js').ViewTransform} */
    this.view = { scale: 1, ox: 0, oy: 0 };
    this.cssWidth = 0;
    this.cssHeight = 0;
  }

  /** Matches the backing store to the element's CSS size and the device pixel ratio. */
  resize() {
    const r = this.canvas.getBoundingClientRect();
    const dpr = globalThis.devicePixelRatio || 1;
    this.cssWidth = Math.max(1, r.width);
    this.cssHeight = Math.max(1, r.height);
    this.canvas.width = Math.round(this.cssWidth * dpr);
    this.canvas.height = Math.round(this.cssHeight * dpr);
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  }

  /**
   * @param {number} px CSS px relative to the canvas
   * @param {number} py
   * @returns {[number, number]} room metres
   */
  toRoom(px, py) { return toRoom(this.view, px, py); }

  /**
   * Index of the speaker under a canvas point, or -1.
   * @param {CanvasModel} model
   * @param {number} px
   * @param {number} py
   */
  speakerAt(model, px, py) {
    let best = -1;
    let bestD = 12;
    model.speakers.forEach((s, i) => {
      const [sx, sy] = toCanvas(this.view, s.position.x, s.position.y);
      const d = Math.hypot(sx - px, sy - py);
      if (d < bestD) { bestD = d; best = i; }
    });
    return best;
  }

  /**
   * Whether a canvas point is on the listener's head.
   * @param {Pose} pose
   * @param {number} px
   * @param {number} py
   */
  isOnListener(pose, px, py) {
    const [lx, ly] = toCanvas(this.view, pose.x, pose.y);
    return Math.hypot(lx - px, ly - py) <= Math.max(16, this.headRadius() * 1.6);
  }

  headRadius() { return Math.max(7, Math.min(16, 0.18 * this.view.scale)); }

  /** @param {CanvasModel} model */
  draw(model) {
    const { ctx } = this;
    if (!this.cssWidth) this.resize();
    this.view = fitRoom(model.room, this.cssWidth, this.cssHeight);
    ctx.clearRect(0, 0, this.cssWidth, this.cssHeight);
    this.drawRoom(model.room);
    for (const im of model.images) this.drawImage(im);
    model.speakers.forEach((s, i) => this.drawSpeaker(s, i === model.hover));
    this.drawListener(model.pose);
    if (model.hover != null && model.hover >= 0 && model.speakers[model.hover]) {
      this.drawLabel(model.speakers[model.hover]);
    }
  }

  /** @param {{width:number, length:number}} room */
  drawRoom(room) {
    const { ctx, view } = this;
    const [x0, y0] = toCanvas(view, 0, 0);
    const w = room.width * view.scale;
    const h = room.length * view.scale;
    ctx.fillStyle = COLORS.room;
    ctx.fillRect(x0, y0 - h, w, h);
    // A 1 m grid gives the scale at a glance (coarser for big halls).
    const step = [1, 2, 5, 10, 20, 50, 100, 500, 1000].find((s) => s * view.scale >= 24) || 1000;
    ctx.strokeStyle = COLORS.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let x = step; x < room.width; x += step) { ctx.moveTo(x0 + x * view.scale, y0); ctx.lineTo(x0 + x * view.scale, y0 - h); }
    for (let y = step; y < room.length; y += step) { ctx.moveTo(x0, y0 - y * view.scale); ctx.lineTo(x0 + w, y0 - y * view.scale); }
    ctx.stroke();
    ctx.strokeStyle = COLORS.wall;
    ctx.lineWidth = 2;
    ctx.strokeRect(x0, y0 - h, w, h);
    ctx.fillStyle = COLORS.label;
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillText(`${room.width} m × ${room.length} m, grid ${step} m`, x0, y0 + 14);
  }

  /** @param {{x:number, y:number, gain:number}} im */
  drawImage(im) {
    const { ctx, view } = this;
    const [x, y] = toCanvas(view, im.x, im.y);
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    // Size and opacity follow the path gain so strong reflections stand out.
    const g = Math.max(0, Math.min(1, im.gain));
    ctx.globalAlpha = 0.15 + 0.6 * Math.sqrt(g);
    ctx.fillStyle = COLORS.image;
    ctx.beginPath();
    ctx.arc(x, y, 2 + 5 * Math.sqrt(g), 0, 2 * Math.PI);
    ctx.fill();
    ctx.globalAlpha = 1;
  }

  /**
   * A speaker symbol (box and cone) pointing along its horizontal facing direction.
   * @param {CanvasModel['speakers'][number]} s
   * @param {boolean} hovered
   */
  drawSpeaker(s, hovered) {
    const { ctx, view } = this;
    const [x, y] = toCanvas(view, s.position.x, s.position.y);
    const a = Math.atan2(s.facing.y, s.facing.x);
    const k = Math.max(5, Math.min(10, 0.12 * view.scale));
    ctx.save();
    ctx.translate(x, y);
    ctx.rotate(-a); // canvas y points down
    ctx.fillStyle = s.isArray ? COLORS.array : COLORS.speaker;
    ctx.strokeStyle = hovered ? '#ffffff' : 'rgba(0,0,0,0.6)';
    ctx.lineWidth = hovered ? 2 : 1;
    ctx.beginPath();
    ctx.rect(-k, -k * 0.5, k * 0.8, k);
    ctx.moveTo(-k * 0.2, -k * 0.5);
    ctx.lineTo(k * 0.7, -k);
    ctx.lineTo(k * 0.7, k);
    ctx.lineTo(-k * 0.2, k * 0.5);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }

  /** @param {Pose} pose */
  drawListener(pose) {
    const { ctx, view } = this;
    const [x, y] = toCanvas(view, pose.x, pose.y);
    const r = this.headRadius();
    ctx.save();
    ctx.translate(x, y);
    ctx.rotate(-pose.yaw);
    ctx.fillStyle = COLORS.listener;
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 1.5;
    // Ears on the left (+y head) and right side, the nose along +x head.
    for (const side of [-1, 1]) {
      ctx.beginPath();
      ctx.ellipse(0, side * r, r * 0.25, r * 0.4, 0, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
    ctx.beginPath();
    ctx.arc(0, 0, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.fillStyle = COLORS.nose;
    ctx.beginPath();
    ctx.moveTo(r * 1.45, 0);
    ctx.lineTo(r * 0.8, -r * 0.3);
    ctx.lineTo(r * 0.8, r * 0.3);
    ctx.closePath();
    ctx.fill();
    ctx.restore();
  }

  /** @param {CanvasModel['speakers'][number]} s */
  drawLabel(s) {
    const { ctx, view } = this;
    const [x, y] = toCanvas(view, s.position.x, s.position.y);
    // fillText draws plain text: scene names can never inject markup.
    ctx.font = '12px system-ui, sans-serif';
    const text = s.name;
    const w = ctx.measureText(text).width + 8;
    ctx.fillStyle = 'rgba(0,0,0,0.75)';
    ctx.fillRect(x + 10, y - 22, w, 18);
    ctx.fillStyle = COLORS.label;
    ctx.fillText(text, x + 14, y - 9);
  }
}
