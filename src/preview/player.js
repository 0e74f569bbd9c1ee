// The preview player (src/preview/player_page.cpp embeds this file in every
// {stem}.preview.html). It plays the source and each variant side by side on one clock, from
// the glTF files embedded in the page, with three.js embedded as module text (no network, no
// other file: the page works from disk).
//
// Contract for tests and pipelines: document.body.dataset.state is "loading", then "playing"
// (or "paused") once every row is loaded and drawn, with dataset.clips = the number of rows;
// "error" when anything fails, with the message shown on the page.
(function () {
  'use strict';
  const body = document.body;
  const status = document.getElementById('status');

  function fail(message) {
    body.dataset.state = 'error';
    status.textContent = 'Error: ' + message;
    status.className = 'error';
  }
  window.addEventListener('error', (event) => fail(event.message || String(event.error)));
  window.addEventListener('unhandledrejection', (event) => fail(String(event.reason)));

  // three.js's modules import each other by relative or bare specifiers, which a page opened
  // from disk cannot resolve; each module becomes a blob URL with its imports rewritten to the
  // blob URLs of the modules it needs, in dependency order.
  const MODULES = [
    ['three.core.js', []],
    ['three.module.js', [['./three.core.js', 'three.core.js']]],
    ['BufferGeometryUtils.js', [['three', 'three.module.js']]],
    ['SkeletonUtils.js', [['three', 'three.module.js']]],
    ['GLTFLoader.js', [['three', 'three.module.js'],
      ['../utils/BufferGeometryUtils.js', 'BufferGeometryUtils.js'],
      ['../utils/SkeletonUtils.js', 'SkeletonUtils.js']]],
    ['OrbitControls.js', [['three', 'three.module.js']]],
  ];

  function moduleUrls() {
    const urls = {};
    for (const [name, imports] of MODULES) {
      const element = document.getElementById('module:' + name);
      if (!element) throw new Error('the page lacks the module ' + name);
      let text = element.textContent;
      for (const [specifier, target] of imports) {
        const quoted = "'" + specifier + "'";
        if (!text.includes(quoted)) throw new Error(name + ' no longer imports ' + specifier);
        text = text.split(quoted).join("'" + urls[target] + "'");
      }
      urls[name] = URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
    }
    return urls;
  }

  function decodeBase64(text) {
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return bytes.buffer;
  }

  const CATEGORY_COLOURS = { outgoing: '#cce0f5', incoming: '#f5dbcc', hold: '#dbdbdb' };
  const SIDE_COLOURS = { left: '#1a808c', right: '#b8542b' };

  async function start() {
    const data = JSON.parse(document.getElementById('preview-data').textContent);
    const urls = moduleUrls();
    const THREE = await import(urls['three.module.js']);
    const { GLTFLoader } = await import(urls['GLTFLoader.js']);
    const { OrbitControls } = await import(urls['OrbitControls.js']);

    const stage = document.getElementById('stage');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setScissorTest(true);
    stage.prepend(renderer.domElement);

    const loader = new GLTFLoader();
    const rows = [];
    for (const row of data.rows) {
      status.textContent = 'Loading ' + row.name + '…';
      const gltf = await loader.parseAsync(decodeBase64(row.gltf), '');
      const clip = gltf.animations.find((a) => a.name === data.clip) || gltf.animations[0];
      if (!clip) throw new Error(row.name + ': the file holds no animation');
      const scene = new THREE.Scene();
      scene.background = new THREE.Color(0xf4f4f2);
      scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.5));
      const sun = new THREE.DirectionalLight(0xffffff, 2.0);
      sun.position.set(3, 6, 4);
      scene.add(sun);
      const grid = new THREE.GridHelper(20, 40, 0x888888, 0xcccccc);
      grid.position.y = data.floor_m;
      scene.add(grid);
      scene.add(gltf.scene);
      let skinned = false;
      gltf.scene.traverse((o) => { if (o.isSkinnedMesh) skinned = true; });
      if (!skinned) {
        const helper = new THREE.SkeletonHelper(gltf.scene);
        helper.material.linewidth = 2;
        scene.add(helper);
      }
      const mixer = new THREE.AnimationMixer(gltf.scene);
      const action = mixer.clipAction(clip);
      action.play();
      action.paused = true;
      const hips = row.hips ? gltf.scene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName(row.hips)) : null;
      rows.push({ ...row, scene, mixer, action, hips, duration: clip.duration });
    }

    const length = Math.max(...rows.map((r) => r.duration), 1e-3);
    const camera = new THREE.PerspectiveCamera(35, 1, 0.05, 200);
    const height = data.height_m;
    const forward = new THREE.Vector3(...data.forward);
    const right = new THREE.Vector3(...data.right);
    // From the character's left side, a little in front: the filmstrip's view, in 3D.
    const target = new THREE.Vector3(0, data.floor_m + height * 0.55, 0);
    camera.position.copy(target).addScaledVector(right, -height * 3.2).addScaledVector(forward, height * 1.2);
    camera.position.y += height * 0.3;
    const controls = new OrbitControls(camera, renderer.domElement);
    controls.target.copy(target);
    controls.update();

    const labels = document.getElementById('labels');
    for (const row of rows) {
      const label = document.createElement('div');
      label.style.color = row.colour;
      label.textContent = row.name;
      const detail = document.createElement('span');
      detail.textContent = row.duration.toFixed(2) + ' s' + (row.detail ? ' · ' + row.detail : '');
      label.appendChild(detail);
      labels.appendChild(label);
    }

    const play = document.getElementById('play');
    const scrub = document.getElementById('scrub');
    const clock = document.getElementById('clock');
    const speed = document.getElementById('speed');
    const loop = document.getElementById('loop');
    const follow = document.getElementById('follow');
    const timeline = document.getElementById('timeline');
    scrub.max = String(length);
    let time = 0;
    let playing = true;

    function setPlaying(on) {
      playing = on;
      play.textContent = on ? 'Pause' : 'Play';
      body.dataset.state = on ? 'playing' : 'paused';
    }
    play.addEventListener('click', () => setPlaying(!playing));
    window.addEventListener('keydown', (event) => {
      if (event.code === 'Space' && event.target.tagName !== 'SELECT') {
        event.preventDefault();
        setPlaying(!playing);
      }
    });
    scrub.addEventListener('input', () => { time = Number(scrub.value); });
    timeline.addEventListener('pointerdown', (event) => {
      const box = timeline.getBoundingClientRect();
      time = Math.min(length, Math.max(0, (event.clientX - box.left - 120) / (box.width - 130) * length));
    });

    const origins = rows.map((r) => (r.hips ? r.hips.getWorldPosition(new THREE.Vector3()) : new THREE.Vector3()));
    const offset = new THREE.Vector3();

    function drawTimeline() {
      const ratio = window.devicePixelRatio || 1;
      const w = timeline.clientWidth;
      const laneHeight = 22;
      const h = rows.length * laneHeight + 8;
      if (timeline.width !== Math.round(w * ratio)) {
        timeline.width = Math.round(w * ratio);
        timeline.height = Math.round(h * ratio);
        timeline.style.height = h + 'px';
      }
      const g = timeline.getContext('2d');
      g.setTransform(ratio, 0, 0, ratio, 0, 0);
      g.clearRect(0, 0, w, h);
      const x0 = 120;
      const span = w - 130;
      const x = (t) => x0 + (t / length) * span;
      g.font = 'bold 12px "DejaVu Sans", sans-serif';
      rows.forEach((row, i) => {
        const y = 4 + i * laneHeight;
        g.fillStyle = row.colour;
        g.fillText(row.name, 8, y + 15);
        for (const p of row.periods) {
          g.fillStyle = CATEGORY_COLOURS[p.category] || '#ddd';
          g.fillRect(x(p.start_s), y + 1, x(p.end_s) - x(p.start_s), laneHeight - 4);
          g.fillStyle = '#333';
          g.fillRect(x(p.start_s), y + 1, 1, laneHeight - 4);
        }
        for (const c of row.contacts) {
          g.fillStyle = SIDE_COLOURS[c.side] || '#333';
          g.fillRect(x(c.start_s), c.side === 'left' ? y + 3 : y + laneHeight - 9, Math.max(2, x(c.end_s) - x(c.start_s)), 4);
        }
      });
      g.fillStyle = '#000';
      g.fillRect(x(time) - 1, 0, 2, h);
    }

    let last = performance.now();
    function frame(now) {
      const dt = Math.min(0.1, (now - last) / 1000);
      last = now;
      if (playing) {
        time += dt * Number(speed.value);
        if (time > length) {
          if (loop.checked) {
            time %= length;
          } else {
            time = length;
            setPlaying(false);
          }
        }
      }
      scrub.value = String(time);
      clock.textContent = time.toFixed(2) + ' / ' + length.toFixed(2) + ' s';

      const w = stage.clientWidth;
      const h = stage.clientHeight;
      renderer.setSize(w, h, false);
      const viewWidth = w / rows.length;
      camera.aspect = viewWidth / h;
      camera.updateProjectionMatrix();
      const basePosition = camera.position.clone();
      const baseTarget = controls.target.clone();
      rows.forEach((row, i) => {
        // Every row holds its last pose once its own clip has ended.
        row.action.time = Math.min(time, row.duration);
        row.mixer.update(0);
        offset.set(0, 0, 0);
        if (follow.checked && row.hips) {
          row.hips.getWorldPosition(offset).sub(origins[i]);
          offset.y = 0;
        }
        camera.position.copy(basePosition).add(offset);
        camera.lookAt(baseTarget.clone().add(offset));
        renderer.setViewport(i * viewWidth, 0, viewWidth, h);
        renderer.setScissor(i * viewWidth, 0, viewWidth, h);
        renderer.render(row.scene, camera);
      });
      camera.position.copy(basePosition);
      camera.lookAt(baseTarget);
      drawTimeline();
      requestAnimationFrame(frame);
    }
    requestAnimationFrame((now) => {
      last = now;
      frame(now);
      status.textContent = data.input + ' — ' + rows.length + ' clips; drag to orbit, scroll to zoom';
      body.dataset.clips = String(rows.length);
      setPlaying(true);
    });
  }

  start().catch((error) => fail(error && error.message ? error.message : String(error)));
})();
