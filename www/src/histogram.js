// Draws the histogram of smallest face angles of input and output on a 2D canvas: bars of the
// output over an outline of the input, both as shares of their own face count.
const INPUT = '#8a94a6';
const OUTPUT = '#2f6fdb';

export function drawHistogram(canvas, input, output, binWidth = 3) {
  const ctx = canvas.getContext('2d');
  const { width, height } = canvas;
  const pad = { left: 34, right: 16, top: 8, bottom: 22 };
  const w = width - pad.left - pad.right;
  const h = height - pad.top - pad.bottom;
  ctx.clearRect(0, 0, width, height);
  const bins = Math.max(input?.length ?? 0, output?.length ?? 0, 20);
  const peak = Math.max(0.05, ...(input ?? []), ...(output ?? []));
  const x = (i) => pad.left + (i / bins) * w;
  const y = (share) => pad.top + h - (share / peak) * h;

  ctx.font = '11px system-ui, sans-serif';
  ctx.fillStyle = '#5b6575';
  ctx.strokeStyle = '#d5d9e0';
  ctx.lineWidth = 1;
  for (let deg = 0; deg <= bins * binWidth; deg += 15) {
    const px = x(deg / binWidth);
    ctx.beginPath();
    ctx.moveTo(px + 0.5, pad.top);
    ctx.lineTo(px + 0.5, pad.top + h);
    ctx.stroke();
    ctx.textAlign = 'center';
    ctx.fillText(`${deg}°`, px, height - 6);
  }
  ctx.textAlign = 'right';
  ctx.fillText(`${Math.round(peak * 100)}%`, pad.left - 4, pad.top + 9);
  ctx.fillText('0', pad.left - 4, pad.top + h);

  if (output) {
    ctx.fillStyle = OUTPUT;
    output.forEach((share, i) => ctx.fillRect(x(i) + 1, y(share), w / bins - 2, pad.top + h - y(share)));
  }
  if (input) {
    ctx.strokeStyle = INPUT;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x(0), y(0));
    input.forEach((share, i) => {
      ctx.lineTo(x(i), y(share));
      ctx.lineTo(x(i + 1), y(share));
    });
    ctx.lineTo(x(input.length), y(0));
    ctx.stroke();
  }
}
