// The detector's depth frames as the twin's evidence and a real run's frames/jobJ_K.json
// keep them (decision_frames.h: at most 160 px wide, 8-bit, 0 no depth, 1..255 near to
// far, the best grasp in the small image's pixels), decoded and drawn on a canvas with
// the grasp. Shared by the 3-D replay (viewer.html) and the pair view of `ggtwin compare`.
(function () {
  'use strict';
  // Decoded once: [{t_s, img (ImageData), grasp, near, far}].
  function decode(frames) {
    return (frames || []).map((f) => {
      const bytes = atob(f.depth8);
      const img = new ImageData(f.width, f.height);
      for (let k = 0; k < bytes.length; ++k) {
        const v = bytes.charCodeAt(k);
        // Near is bright, the farthest depth dark grey, no depth black.
        const g = v === 0 ? 0 : Math.round(255 - (v - 1) * 200 / 254);
        img.data[4 * k] = img.data[4 * k + 1] = img.data[4 * k + 2] = g;
        img.data[4 * k + 3] = 255;
      }
      return { t_s: f.t_s, img: img, grasp: f.grasp, near: f.near_m, far: f.far_m };
    });
  }
  // The index of the latest frame at or before t_s, -1 for none yet.
  function latestAt(frames, t_s) {
    let k = -1;
    while (k + 1 < frames.length && frames[k + 1].t_s <= t_s + 1e-9) ++k;
    return k;
  }
  // Draws frame f (null: black) scaled to fit the canvas, its grasp as a red line;
  // returns the grasp's ends in the canvas' pixels, or null.
  function draw(canvas, f) {
    const ctx = canvas.getContext('2d');
    ctx.fillStyle = '#000';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    if (!f) return null;
    const small = document.createElement('canvas');
    small.width = f.img.width;
    small.height = f.img.height;
    small.getContext('2d').putImageData(f.img, 0, 0);
    const s = Math.min(canvas.width / f.img.width, canvas.height / f.img.height);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(small, 0, 0, f.img.width * s, f.img.height * s);
    if (!f.grasp) return null;
    const [u, v, a, w] = f.grasp;
    const dx = Math.cos(a) * w / 2 * s, dy = -Math.sin(a) * w / 2 * s;
    const ends = [u * s - dx, v * s - dy, u * s + dx, v * s + dy];
    ctx.strokeStyle = '#f22';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(ends[0], ends[1]);
    ctx.lineTo(ends[2], ends[3]);
    ctx.stroke();
    return ends;
  }
  window.GgtwinDepthFrames = { decode: decode, latestAt: latestAt, draw: draw };
})();
