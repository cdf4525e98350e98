// N skeletons side by side in one three.js scene: forward kinematics of the answer's local
// quaternions on the BVH rest translations, bones as cylinders, joints as spheres (hover shows
// their names), a perspective camera that frames them, orbit controls, a floor grid and lights.
// Beside each skeleton stands its sample's skinned mannequin when one is given (setAvatars).
import {
  AmbientLight, Box3, Color, CylinderGeometry, DirectionalLight, GridHelper, Group, HemisphereLight, Mesh,
  MeshStandardMaterial, PerspectiveCamera, Quaternion, Raycaster, Scene, SphereGeometry, Vector2, Vector3, WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

export const COLOURS = [0x2457c5, 0xd0542a, 0x2e9d5b, 0x8e44ad, 0xc79a00, 0x00838f, 0xad1457, 0x5d6d7e];
const UP = new Vector3(0, 1, 0);
const CENTIMETRES_PER_METRE = 100; // the BVH skeleton is in centimetres, VRM avatars in metres

/** Global joint positions [J] (Vector3) and rotations [J] (Quaternion) for one frame [[w,x,y,z] per joint]. */
export function forwardKinematics(rig, frame) {
  const J = rig.names.length;
  const positions = new Array(J), rotations = new Array(J);
  for (let j = 0; j < J; j++) {
    const [w, x, y, z] = frame[j];
    const local = new Quaternion(x, y, z, w);
    const p = rig.parents[j];
    const t = rig.translations[j];
    if (p < 0) {
      positions[j] = new Vector3(t[0], t[1], t[2]);
      rotations[j] = local;
    } else {
      positions[j] = new Vector3(t[0], t[1], t[2]).applyQuaternion(rotations[p]).add(positions[p]);
      rotations[j] = rotations[p].clone().multiply(local);
    }
  }
  return { positions, rotations };
}

/** Segments [parentPosition, childPosition] for one pose: joint bones, then end sites. */
function segments(rig, pose) {
  const list = [];
  rig.parents.forEach((p, j) => { if (p >= 0) list.push([pose.positions[p], pose.positions[j]]); });
  for (const site of rig.endSites) {
    if (site.parent < 0) continue;
    const [x, y, z] = site.offset;
    const tip = new Vector3(x, y, z).applyQuaternion(pose.rotations[site.parent]).add(pose.positions[site.parent]);
    list.push([pose.positions[site.parent], tip]);
  }
  return list;
}

class SkeletonFigure {
  constructor(rig, index, scale) {
    this.rig = rig;
    this.group = new Group();
    const colour = COLOURS[index % COLOURS.length];
    const boneMaterial = new MeshStandardMaterial({ color: colour, roughness: 0.6 });
    this.jointMaterial = new MeshStandardMaterial({ color: 0xf2f2f2, roughness: 0.4 });
    this.hoverMaterial = new MeshStandardMaterial({ color: 0xffc400, emissive: 0x553300 });
    const boneGeometry = new CylinderGeometry(scale * 0.012, scale * 0.012, 1, 8);
    boneGeometry.translate(0, 0.5, 0); // from 0 to 1 along +Y
    const jointGeometry = new SphereGeometry(scale * 0.02, 12, 8);
    this.joints = rig.names.map((name, j) => {
      const mesh = new Mesh(jointGeometry, this.jointMaterial);
      mesh.userData = { joint: name, index: j, sample: index };
      this.group.add(mesh);
      return mesh;
    });
    const count = rig.parents.filter((p) => p >= 0).length + rig.endSites.filter((s) => s.parent >= 0).length;
    this.bones = Array.from({ length: count }, () => {
      const mesh = new Mesh(boneGeometry, boneMaterial);
      this.group.add(mesh);
      return mesh;
    });
  }

  setPose(frame) {
    const pose = forwardKinematics(this.rig, frame);
    pose.positions.forEach((p, j) => this.joints[j].position.copy(p));
    const direction = new Vector3();
    segments(this.rig, pose).forEach(([a, b], k) => {
      const bone = this.bones[k];
      direction.subVectors(b, a);
      const length = direction.length();
      bone.position.copy(a);
      bone.scale.set(1, Math.max(length, 1e-6), 1);
      if (length > 1e-9) bone.quaternion.setFromUnitVectors(UP, direction.divideScalar(length));
    });
    return pose;
  }
}

/** The 3D view: build(rig, samples) once per answer, then showFrame(i) from the player. */
export class SkeletonView {
  constructor(canvas, labels, tooltip) {
    this.canvas = canvas;
    this.labels = labels;
    this.tooltip = tooltip;
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.scene = new Scene();
    this.scene.background = new Color(0xdfe4ec);
    this.scene.add(new HemisphereLight(0xffffff, 0x8a8f99, 1.6));
    this.scene.add(new AmbientLight(0xffffff, 0.3));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, 2, 1.5);
    this.scene.add(sun);
    this.camera = new PerspectiveCamera(40, 1, 0.01, 1000);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener("change", () => this.render());
    this.raycaster = new Raycaster();
    this.pointer = null;
    this.hovered = null;
    canvas.addEventListener("pointermove", (e) => this.hover(e));
    canvas.addEventListener("pointerleave", () => this.hover(null));
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.figures = [];
    this.avatars = [];
    this.root = null;
  }

  /** rig: {names, parents, translations, endSites}; samples: [{seed, frames}] from the JSON answer. */
  build(rig, samples) {
    if (this.root) this.scene.remove(this.root);
    this.root = new Group();
    this.scene.add(this.root);
    this.samples = samples;
    // The size of the body, from the first frame of the first sample.
    const first = forwardKinematics(rig, samples[0].frames[0]).positions;
    const box = new Box3().setFromPoints(first);
    const size = box.getSize(new Vector3());
    const scale = Math.max(size.x, size.y, size.z) || 1;
    const spacing = scale * 2; // each sample's slot: its skeleton, and its mannequin beside it
    const centre = box.getCenter(new Vector3());
    this.slots = samples.map((_, i) => (i - (samples.length - 1) / 2) * spacing);
    this.figures = samples.map((sample, i) => {
      const figure = new SkeletonFigure(rig, i, scale);
      figure.group.position.set(this.slots[i] - scale * 0.45 - centre.x, 0, -centre.z);
      this.root.add(figure.group);
      return figure;
    });
    this.avatars = [];
    this.avatarPlace = { dx: scale * 0.45, z: -centre.z };
    const floor = box.min.y;
    this.floor = floor;
    const width = spacing * samples.length;
    const grid = new GridHelper(Math.ceil(width * 1.4 / scale) * scale, Math.ceil(width * 1.4 / scale) * 4, 0x8a93a6, 0xb9c0cc);
    grid.position.y = floor;
    this.root.add(grid);
    this.labels.replaceChildren(...samples.map((s) => {
      const label = document.createElement("div");
      label.textContent = `seed ${s.seed}`;
      return label;
    }));
    this.labelHeight = box.max.y + scale * 0.08;
    this.frame(new Vector3(0, (box.min.y + box.max.y) / 2, 0), width, size.y);
    this.showFrame(0);
  }

  /** Point the camera at `target` so a width × height area fills the view with a margin. */
  frame(target, width, height) {
    this.framing = { target, width, height };
    const aspect = this.camera.aspect;
    const fov = (this.camera.fov * Math.PI) / 180;
    const fitHeight = Math.max(height, width / aspect) * 1.15;
    const distance = fitHeight / (2 * Math.tan(fov / 2));
    this.camera.position.set(target.x, target.y + height * 0.15, target.z + distance + width * 0.05);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(target);
    this.controls.update();
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    if (this.framing) this.frame(this.framing.target, this.framing.width, this.framing.height);
    this.render();
  }

  /** avatars[i] (avatar.js's AvatarPlayer) stands beside skeleton i and plays at `fps`, frame by frame with it. */
  setAvatars(avatars, fps) {
    this.avatars.forEach((avatar) => this.root.remove(avatar.vrm.scene));
    this.avatars = avatars;
    this.avatarFps = fps;
    avatars.forEach((avatar, i) => {
      const scene = avatar.vrm.scene;
      scene.scale.setScalar(CENTIMETRES_PER_METRE);
      scene.position.set(this.slots[i] + this.avatarPlace.dx, this.floor, this.avatarPlace.z);
      this.root.add(scene);
    });
    this.showFrame(this.shownFrame || 0);
  }

  showFrame(index) {
    if (!this.figures.length) return;
    this.shownFrame = index;
    this.figures.forEach((figure, i) => {
      const frames = this.samples[i].frames;
      figure.setPose(frames[Math.min(index, frames.length - 1)]);
    });
    this.avatars.forEach((avatar) => avatar.showTime(index / this.avatarFps));
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.placeLabels();
    if (this.pointer) this.pick();
  }

  placeLabels() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    this.figures.forEach((figure, i) => {
      const p = new Vector3(this.slots[i], this.labelHeight, figure.group.position.z).project(this.camera);
      const label = this.labels.children[i];
      if (!label) return;
      label.style.left = `${((p.x + 1) / 2) * w}px`;
      label.style.top = `${((1 - p.y) / 2) * h}px`;
    });
  }

  /** Where joint `joint` of sample `sample` is drawn, in CSS pixels of the canvas (for tests and tools). */
  screenPosition(sample, joint) {
    const mesh = this.figures[sample].joints[joint];
    const p = mesh.getWorldPosition(new Vector3()).project(this.camera);
    return { x: ((p.x + 1) / 2) * this.canvas.clientWidth, y: ((1 - p.y) / 2) * this.canvas.clientHeight };
  }

  /** The drawn joint positions of sample `sample` in its own frame (before it is placed in the row). */
  jointPositions(sample) {
    return this.figures[sample].joints.map((mesh) => mesh.position.toArray());
  }

  hover(event) {
    if (!event) {
      this.pointer = null;
    } else {
      const rect = this.canvas.getBoundingClientRect();
      this.pointer = { x: event.clientX - rect.left, y: event.clientY - rect.top, w: rect.width, h: rect.height };
    }
    this.pick();
  }

  /** Raycast the joint spheres under the pointer; show the joint's name. */
  pick() {
    let hit = null;
    if (this.pointer && this.figures.length) {
      const { x, y, w, h } = this.pointer;
      this.raycaster.setFromCamera(new Vector2((x / w) * 2 - 1, -(y / h) * 2 + 1), this.camera);
      const joints = this.figures.flatMap((f) => f.joints);
      hit = this.raycaster.intersectObjects(joints, false)[0]?.object || null;
    }
    if (hit !== this.hovered) {
      if (this.hovered) this.hovered.material = this.figures[this.hovered.userData.sample]?.jointMaterial || this.hovered.material;
      if (hit) hit.material = this.figures[hit.userData.sample].hoverMaterial;
      this.hovered = hit;
      this.renderer.render(this.scene, this.camera);
    }
    if (hit) {
      this.tooltip.hidden = false;
      this.tooltip.textContent = `${hit.userData.joint} · sample ${hit.userData.sample + 1}`;
      this.tooltip.style.left = `${this.pointer.x + 12}px`;
      this.tooltip.style.top = `${this.pointer.y + 12}px`;
    } else {
      this.tooltip.hidden = true;
    }
  }
}
