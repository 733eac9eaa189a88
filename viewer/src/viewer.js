// The 3D replay of one evaluation: the biped's real geoms posed frame by frame, a ground grid,
// footprints, the waist's path, a following camera, play / pause / speed / scrubber, and the
// joint angles and motor outputs beside it with a cursor at the current time.
import * as THREE from 'three';
import uPlot from 'uplot';

// The trunk, then each leg's upper and lower body (a body plan's order): the biped's left leg brown, right green.
const BODY_COLOURS = [0x4f6d8f, 0x8f5a4f, 0xb07a6a, 0x4f8f62, 0x6ab07e, 0x6a4f8f, 0x8a7ab0, 0x4f858f, 0x6aa5b0,
  0x8f874f, 0xb0a86a, 0x8f4f79, 0xb06a9a];
// One colour per leg, in the body's leg order (the biped: left, right).
const LEG_COLOURS = ['#c0504d', '#4f81bd', '#9bbb59', '#8064a2', '#f79646', '#4bacc6'];

function poseOf(frames, base, body) {
  const o = base + 1 + body * 7;
  return [frames[o], frames[o + 1], frames[o + 2], frames[o + 3], frames[o + 4], frames[o + 5], frames[o + 6]];
}

// The ground: a plane with a 1 ul grid drawn into a repeating texture.
function groundPlane(plain) {
  const tile = document.createElement('canvas');
  tile.width = tile.height = 64;
  const context = tile.getContext('2d');
  context.fillStyle = '#dfe5ec';
  context.fillRect(0, 0, 64, 64);
  context.strokeStyle = '#9fadbd';
  context.lineWidth = 2;
  context.strokeRect(0, 0, 64, 64);
  if (plain) {  // few colours for GIFs: the ground does not change as the camera follows
    return new THREE.Mesh(new THREE.PlaneGeometry(400, 400), new THREE.MeshBasicMaterial({ color: 0xdfe5ec }));
  }
  const texture = new THREE.CanvasTexture(tile);
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.repeat.set(400, 400);
  texture.anisotropy = 4;
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(400, 400), new THREE.MeshStandardMaterial({ map: texture, roughness: 1 }));
  plane.position.z = -0.001;
  return plane;
}

// The task's terrain (the replay header's "ground"): its boxes (steps, bars) and its height grid
// (bumps), in the simulation's frame. Replays from before terrains have none: a flat plane.
function terrainMeshes(ground) {
  const meshes = [];
  if (!ground) return meshes;
  // Neighbouring boxes in two shades, so that each step or bar stands out from the next.
  const shades = [0xc9b79c, 0x9c8a70].map((color) => new THREE.MeshStandardMaterial({ color, roughness: 0.9 }));
  const edge = new THREE.LineBasicMaterial({ color: 0x4a3c2a });
  for (const [i, box] of ground.boxes.entries()) {
    const geometry = new THREE.BoxGeometry(...box.sides);
    const mesh = new THREE.Mesh(geometry, shades[i % 2]);
    mesh.position.set(...box.position);
    mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry), edge));
    meshes.push(mesh);
  }
  const grid = ground.grid;
  if (grid) {
    // Coloured by height, dark in the hollows and light on the tops, so that the relief shows.
    const vertices = new Float32Array(grid.columns * grid.rows * 3);
    const colours = new Float32Array(grid.columns * grid.rows * 3);
    const top = grid.heights.reduce((a, b) => Math.max(a, b), 1e-9);
    const low = new THREE.Color(0x7d6a4f), high = new THREE.Color(0xe6d8c0), colour = new THREE.Color();
    for (let r = 0; r < grid.rows; ++r) {
      for (let c = 0; c < grid.columns; ++c) {
        const i = r * grid.columns + c;
        vertices.set([grid.x0 + c * grid.dx, grid.y0 + r * grid.dy, grid.heights[i]], i * 3);
        colour.lerpColors(low, high, grid.heights[i] / top);
        colours.set([colour.r, colour.g, colour.b], i * 3);
      }
    }
    const index = [];
    for (let r = 0; r + 1 < grid.rows; ++r) {
      for (let c = 0; c + 1 < grid.columns; ++c) {
        const a = r * grid.columns + c, b = a + 1, d = a + grid.columns, e = d + 1;
        index.push(a, d, b, b, d, e);
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(vertices, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    geometry.setIndex(index);
    geometry.computeVertexNormals();
    meshes.push(new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 1, side: THREE.DoubleSide })));
  }
  return meshes;
}

function makeShapeMesh(shape) {
  const colour = shape.foot ? 0x333333 : BODY_COLOURS[shape.body] ?? 0x888888;
  const material = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.6, metalness: 0.1 });
  let geometry;
  if (shape.kind === 'cylinder') {
    geometry = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 24);
    geometry.rotateX(Math.PI / 2);  // three's cylinders run along y, ODE's along z
  } else if (shape.kind === 'box') {
    geometry = new THREE.BoxGeometry(...shape.sides);
  } else {
    geometry = new THREE.SphereGeometry(shape.radius, 20, 14);
  }
  const mesh = new THREE.Mesh(geometry, material);
  mesh.position.set(...shape.position);
  const [w, x, y, z] = shape.quaternion;
  mesh.quaternion.set(x, y, z, w);
  return mesh;
}

// Footfalls: the frames where a foot's contact sensor turns on, and where the foot was.
function footfalls(replay) {
  const { header, frames, count } = replay;
  const list = [];
  const feet = header.shapes.filter((s) => s.foot);
  const previous = [];  // per leg: its contact the frame before
  for (let f = 0; f < count; ++f) {
    const base = f * header.stride;
    for (const foot of feet) {
      const on = frames[base + header.offsets.contact + foot.side] > 0.5;
      if (on && !previous[foot.side]) {
        const p = footPosition(frames, base, foot);
        list.push({ frame: f, side: foot.side, x: p.x, y: p.y, z: p.z - (foot.radius ?? 0) });
      }
      previous[foot.side] = on;
    }
  }
  return list;
}

function footPosition(frames, base, foot) {
  const [px, py, pz, qw, qx, qy, qz] = poseOf(frames, base, foot.body);
  const offset = new THREE.Vector3(...foot.position).applyQuaternion(new THREE.Quaternion(qx, qy, qz, qw));
  return new THREE.Vector3(px, py, pz).add(offset);
}

function chart(element, title, names, replay, offset, range) {
  const { header, frames, count } = replay;
  const time = new Float64Array(count);
  const series = names.map(() => new Float64Array(count));
  for (let f = 0; f < count; ++f) {
    const base = f * header.stride;
    time[f] = frames[base];
    names.forEach((_, k) => { series[k][f] = frames[base + offset + k]; });
  }
  const width = Math.max(240, element.clientWidth - 8);
  return new uPlot({
    title, width, height: 170,
    scales: { x: { time: false }, y: range ? { range } : {} },
    axes: [{ label: 's' }, {}],
    legend: { live: false },
    cursor: { drag: { x: false, y: false } },
    series: [{ label: 't' }, ...names.map((name, k) => ({
      label: name, width: 1.2, stroke: LEG_COLOURS[Math.floor(k / 3) % LEG_COLOURS.length], dash: k % 3 === 0 ? [] : k % 3 === 1 ? [6, 3] : [2, 2],
    }))],
  }, [time, ...series], element);
}

export function createReplay(container, replay, options = {}) {
  const { header, frames, count } = replay;
  const stride = header.stride;
  container.classList.add('bipedevo-replay');
  container.innerHTML = `
    <div class="stage"><canvas></canvas>
      <div class="caption"></div>
      <div class="controls">
        <button class="play" title="play / pause">Pause</button>
        <select class="speed" title="speed">
          <option value="0.25">0.25x</option><option value="0.5">0.5x</option><option value="1" selected>1x</option>
          <option value="2">2x</option><option value="4">4x</option></select>
        <input class="scrub" type="range" min="0" max="${count - 1}" value="0" step="1">
        <span class="clock"></span>
      </div></div>
    <div class="charts"><div class="angles"></div><div class="motors"></div></div>`;
  const canvas = container.querySelector('canvas');
  const caption = container.querySelector('.caption');
  const about = header.about ?? {};
  caption.textContent = `${about.controller ?? ''} · fitness ${Number(about.fitness).toFixed(3)} ul · ${about.steps} steps (${about.stop})` +
    (about.origin ? ` · ${about.origin}` : '');

  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xeef2f6);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1000);
  // On a slope the simulation tilts gravity, not the plane: the camera's up is against gravity.
  const ground = header.ground;
  const tilt = ground && ground.terrain === 'slope' ? ground.slope_deg * Math.PI / 180 : 0;
  camera.up.set(Math.sin(tilt), 0, Math.cos(tilt));
  // On steps and bumps the camera follows the waist up and down.
  const rises = ground && (ground.terrain === 'steps' || ground.terrain === 'bumps');
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(10, -20, 30);
  scene.add(sun);

  const height = header.waist_height;
  scene.fog = new THREE.Fog(0xeef2f6, 6 * height, 22 * height);
  if (!ground || ground.terrain !== 'steps') {
    const plane = groundPlane(options.plainGround === true);
    if (ground && ground.grid) plane.position.z = -0.005;  // under the bumps' flat parts
    scene.add(plane);
  }
  for (const mesh of terrainMeshes(ground)) scene.add(mesh);

  const bodies = [];
  for (let b = 0; b < header.bodies; ++b) { const g = new THREE.Group(); bodies.push(g); scene.add(g); }
  const feetMeshes = [];
  const legCount = header.legs ? header.legs.length : 2;  // replays from before bodies of more legs name none
  for (const shape of header.shapes) {
    const mesh = makeShapeMesh(shape);
    bodies[shape.body].add(mesh);
    if (shape.foot) feetMeshes[shape.side] = mesh;
  }

  const path = new Float32Array(count * 3);
  for (let f = 0; f < count; ++f) {
    const [x, y] = poseOf(frames, f * stride, 0);
    path.set([x, y, 0.02], f * 3);
  }
  const pathGeometry = new THREE.BufferGeometry();
  pathGeometry.setAttribute('position', new THREE.BufferAttribute(path, 3));
  scene.add(new THREE.Line(pathGeometry, new THREE.LineBasicMaterial({ color: 0x2a6f2a })));

  // Footprints: one instanced mesh (a draw call for all of them), shown up to the current frame.
  const prints = footfalls(replay);
  // A footprint's radius is an eighth of the waist's height (0.45 ul on the paper's 3.6 ul biped).
  const printMesh = new THREE.InstancedMesh(new THREE.CircleGeometry(height / 8, 20),
    new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.55 }), Math.max(1, prints.length));
  const place = new THREE.Matrix4();
  prints.forEach((p, i) => {
    printMesh.setMatrixAt(i, place.makeTranslation(p.x, p.y, rises ? p.z + 0.01 : 0.01));
    printMesh.setColorAt(i, new THREE.Color(LEG_COLOURS[p.side % LEG_COLOURS.length]));
  });
  printMesh.count = 0;
  scene.add(printMesh);

  const jointNames = header.joint_names;
  const angles = chart(container.querySelector('.angles'), 'joint angles (rad)', jointNames, replay, header.offsets.angle);
  const motors = chart(container.querySelector('.motors'), 'motor neuron outputs', jointNames, replay, header.offsets.motor, [-1.05, 1.05]);
  const cursors = [angles, motors].map((u) => {
    const line = document.createElement('div');
    line.className = 'cursor-line';
    u.over.appendChild(line);
    return { u, line };
  });

  const scrub = container.querySelector('.scrub');
  const clock = container.querySelector('.clock');
  const playButton = container.querySelector('.play');
  const speedSelect = container.querySelector('.speed');
  let frame = 0;
  let playing = options.autoplay !== false;
  let speed = 1;
  let clockTime = 0;
  const target = new THREE.Vector3();
  let cameraReady = false;

  function resize() {
    const w = canvas.parentElement.clientWidth, h = canvas.parentElement.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
  }

  function pose(f, snap) {
    frame = Math.max(0, Math.min(count - 1, f));
    const base = frame * stride;
    for (let b = 0; b < header.bodies; ++b) {
      const [px, py, pz, qw, qx, qy, qz] = poseOf(frames, base, b);
      bodies[b].position.set(px, py, pz);
      bodies[b].quaternion.set(qx, qy, qz, qw);
    }
    for (let side = 0; side < legCount; ++side) {
      const on = frames[base + header.offsets.contact + side] > 0.5;
      if (feetMeshes[side]) feetMeshes[side].material.color.set(on ? 0xf0a020 : 0x333333);
    }
    let shown = 0;
    while (shown < prints.length && prints[shown].frame <= frame) shown++;
    printMesh.count = shown;
    pathGeometry.setDrawRange(0, frame + 1);
    const [wx, wy, wz] = poseOf(frames, base, 0);
    const goal = new THREE.Vector3(wx, wy, rises ? wz - height : 0);
    if (snap || !cameraReady) { target.copy(goal); cameraReady = true; } else target.lerp(goal, 0.08);
    const lift = new THREE.Vector3(camera.up.x, camera.up.y, camera.up.z);
    camera.position.set(target.x + 2.0 * height, target.y - 2.9 * height, target.z).addScaledVector(lift, 1.1 * height);
    camera.lookAt(new THREE.Vector3(target.x, target.y, target.z).addScaledVector(lift, 0.45 * height));
    scrub.value = String(frame);
    const t = frames[base];
    clock.textContent = `${t.toFixed(2)} s · step ${frame + 1} / ${count}`;
    for (const { u, line } of cursors) line.style.left = `${u.valToPos(t, 'x')}px`;
  }

  function render() { renderer.render(scene, camera); }

  let last = null;
  function tick(now) {
    if (last !== null && playing) {
      clockTime += ((now - last) / 1000) * speed;
      let f = Math.floor(clockTime / header.time_step_s);
      if (f >= count) { f = 0; clockTime = 0; }
      pose(f, false);
    }
    last = now;
    render();
    if (!stopped) requestAnimationFrame(tick);
  }
  let stopped = options.manual === true;

  playButton.addEventListener('click', () => { playing = !playing; playButton.textContent = playing ? 'Pause' : 'Play'; });
  speedSelect.addEventListener('change', () => { speed = Number(speedSelect.value); });
  scrub.addEventListener('input', () => { clockTime = Number(scrub.value) * header.time_step_s; pose(Number(scrub.value), true); render(); });
  window.addEventListener('resize', () => { resize(); render(); });

  resize();
  pose(0, true);
  render();
  if (!stopped) requestAnimationFrame(tick);
  playButton.textContent = playing ? 'Pause' : 'Play';

  return {
    count, timeStep: header.time_step_s, header,
    // For headless capture: pose a frame (the camera follows smoothly unless `snap`), draw it.
    seek(f, snap = true) { playing = false; pose(f, snap); render(); },
    frame: () => frame,
    dispose() { stopped = true; renderer.dispose(); },
  };
}
