// The 3D view (three.js): every design's links, carrier, rockers, rods, dampers and wheel at one
// position of the travel, the envelopes of the chassis joints, orbit controls. The positions are
// the report's own (suspopt swept each design); the page only places what it is given.
import {
  AmbientLight, BoxGeometry, BufferAttribute, BufferGeometry, Color, CylinderGeometry,
  DirectionalLight, DoubleSide, EdgesGeometry, GridHelper, Group, LineBasicMaterial, LineSegments,
  Mesh, MeshLambertMaterial, PerspectiveCamera, Quaternion, Scene, SphereGeometry, Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import { designColour } from './format.js';

const UP = new Vector3(0, 1, 0);  // a CylinderGeometry's own axis
const BACKGROUND = 0xeef1f4;

// Radius of a part's bars, as a fraction of the wheel radius.
const BAR = { link: 0.018, carrier: 0.024, rocker: 0.02, rod: 0.012, damper: 0.03 };

function key(travel) {
  return travel.toFixed(6);
}

class DesignView {
  constructor(design, topology, colour, pale, radius) {
    this.design = design;
    this.topology = topology;
    this.group = new Group();
    this.hidden = false;
    this.index = new Map(design.travel.map((t, i) => [key(t), i]));
    const opacity = pale ? 0.45 : 1.0;
    const material = new MeshLambertMaterial({
      color: new Color(colour), transparent: pale, opacity, depthWrite: !pale,
    });
    const face = new MeshLambertMaterial({
      color: new Color(colour), transparent: true, opacity: pale ? 0.15 : 0.3, side: DoubleSide,
      depthWrite: false,
    });
    const cylinder = new CylinderGeometry(1, 1, 1, 10);
    this.points = topology.points.map((p) => {
      const mesh = new Mesh(new SphereGeometry(radius * (p.fixed ? 0.04 : 0.03), 14, 10), material);
      this.group.add(mesh);
      return mesh;
    });
    this.bars = [];
    this.faces = [];
    for (const part of topology.parts) {
      for (const [a, b] of part.segments) {
        const mesh = new Mesh(cylinder, material);
        mesh.userData = { a, b, r: radius * (BAR[part.kind] || 0.02) };
        this.group.add(mesh);
        this.bars.push(mesh);
      }
      if (part.triangles.length > 0) {
        const geometry = new BufferGeometry();
        geometry.setAttribute('position',
          new BufferAttribute(new Float32Array(part.triangles.length * 9), 3));
        const mesh = new Mesh(geometry, face);
        mesh.userData = { triangles: part.triangles };
        this.group.add(mesh);
        this.faces.push(mesh);
      }
    }
    const width = 0.65 * radius;  // a drawn tyre width: the files give none
    const tyre = new CylinderGeometry(radius, radius, width, 64, 1, true);
    this.wheel = new Group();
    this.wheel.add(new Mesh(tyre, new MeshLambertMaterial({
      color: new Color(colour), transparent: true, opacity: pale ? 0.12 : 0.22, side: DoubleSide,
      depthWrite: false,
    })));
    this.wheel.add(new LineSegments(new EdgesGeometry(tyre, 30),
      new LineBasicMaterial({ color: new Color(colour), transparent: pale, opacity })));
    this.group.add(this.wheel);
  }

  // Places every part at the design's position with this travel; hides the design where it has
  // none (its sweep stopped short).
  show(travel) {
    const i = this.index.get(key(travel));
    this.group.visible = i !== undefined && !this.hidden;
    if (i === undefined) return;
    const frame = this.design.frames[i];
    const at = (k) => new Vector3(frame[3 * k], frame[3 * k + 1], frame[3 * k + 2]);
    this.points.forEach((mesh, k) => mesh.position.copy(at(k)));
    for (const bar of this.bars) {
      const a = at(bar.userData.a);
      const b = at(bar.userData.b);
      const along = b.clone().sub(a);
      const length = along.length();
      bar.visible = length > 1e-9;
      if (!bar.visible) continue;
      bar.position.copy(a).add(b).multiplyScalar(0.5);
      bar.quaternion.setFromUnitVectors(UP, along.divideScalar(length));
      bar.scale.set(bar.userData.r, length, bar.userData.r);
    }
    for (const face of this.faces) {
      const positions = face.geometry.getAttribute('position');
      face.userData.triangles.forEach((t, n) => {
        t.forEach((k, c) => positions.setXYZ(3 * n + c, frame[3 * k], frame[3 * k + 1],
          frame[3 * k + 2]));
      });
      positions.needsUpdate = true;
      face.geometry.computeVertexNormals();
      face.geometry.computeBoundingSphere();
    }
    const w = this.design.wheel[i];
    this.wheel.position.set(...w.centre);
    this.wheel.quaternion.copy(new Quaternion().setFromUnitVectors(UP, new Vector3(...w.axis)));
  }
}

export class SceneView {
  constructor(container, data) {
    const topology = data.topology;
    const radius = topology.wheel_radius_mm;
    this.container = container;
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(BACKGROUND);
    container.appendChild(this.renderer.domElement);
    this.scene = new Scene();
    this.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(-1, 2, 3);
    this.scene.add(sun);

    const drawn = data.designs.filter((d) => d.travel.length > 0);
    const several = data.designs.length > 1;
    // One view per design that reached its design position, by the design's index.
    this.views = new Map();
    data.designs.forEach((design, index) => {
      if (design.travel.length === 0) return;
      const view = new DesignView(design, topology, designColour(several ? index : 1),
        several && index === 0, radius);
      this.scene.add(view.group);
      this.views.set(index, view);
    });

    for (const envelope of topology.envelopes) {
      const min = new Vector3(...envelope.min);
      const max = new Vector3(...envelope.max);
      const size = max.clone().sub(min);
      const box = new LineSegments(
        new EdgesGeometry(new BoxGeometry(Math.max(size.x, 1e-3), Math.max(size.y, 1e-3),
          Math.max(size.z, 1e-3))),
        new LineBasicMaterial({ color: 0x7f8893, transparent: true, opacity: 0.6 }));
      box.position.copy(min.add(max).multiplyScalar(0.5));
      this.scene.add(box);
    }

    // The view frames the first design at its design position (travel 0).
    const first = drawn[0];
    const design = Math.max(first.travel.indexOf(0), 0);
    const frame = first.frames[design];
    const lo = new Vector3(Infinity, Infinity, Infinity);
    const hi = new Vector3(-Infinity, -Infinity, -Infinity);
    for (let k = 0; k < frame.length; k += 3) {
      const p = new Vector3(frame[k], frame[k + 1], frame[k + 2]);
      lo.min(p);
      hi.max(p);
    }
    const centre = lo.clone().add(hi).multiplyScalar(0.5);
    const span = Math.max(hi.clone().sub(lo).length(), 2 * radius);
    const wheelCentre = new Vector3(...first.wheel[design].centre);
    const ground = new GridHelper(4 * span, 24, 0xb5bcc4, 0xd3d8dd);
    ground.rotation.x = Math.PI / 2;
    ground.position.set(centre.x, centre.y, wheelCentre.z - radius);
    this.scene.add(ground);

    this.camera = new PerspectiveCamera(35, 1, span / 100, span * 50);
    this.camera.up.set(0, 0, 1);
    this.camera.position.copy(centre).add(new Vector3(-1.15, 1.65, 0.8).multiplyScalar(span));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const width = this.container.clientWidth || 800;
    const height = this.container.clientHeight || 520;
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  show(travel) {
    this.travel = travel;
    for (const view of this.views.values()) view.show(travel);
    this.render();
  }

  // Shows or hides design `index` (the legend's check boxes).
  setVisible(index, visible) {
    const view = this.views.get(index);
    if (!view) return;
    view.hidden = !visible;
    if (this.travel === undefined) return;
    view.show(this.travel);
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
