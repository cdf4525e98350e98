// Skinned mannequins played the way a VRM user plays the service's answer: each sample's VRM
// Animation (.vrma) is read by three-vrm's VRMAnimationLoaderPlugin and turned into a clip by
// createVRMAnimationClip for a VRM humanoid. The mannequin is built here, from the animation's own
// rest skeleton (the VRM T-pose): capsules skinned to its bones, no downloaded asset.
import {
  AnimationMixer, Bone, Box3, CapsuleGeometry, Float32BufferAttribute, Group, LoopOnce, MeshStandardMaterial, Quaternion,
  Skeleton, SkinnedMesh, SphereGeometry, Uint16BufferAttribute, Vector3,
} from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { clone as cloneSkinned } from "three/examples/jsm/utils/SkeletonUtils.js";
import { mergeGeometries } from "three/examples/jsm/utils/BufferGeometryUtils.js";
import { VRMCore, VRMHumanoid, VRMLoaderPlugin } from "@pixiv/three-vrm";
import { createVRMAnimationClip, VRMAnimationLoaderPlugin } from "@pixiv/three-vrm-animation";

const UP = new Vector3(0, 1, 0);
// Capsule radius of the segment from each bone towards its child, in metres.
const RADII = {
  hips: 0.1, spine: 0.11, chest: 0.12, upperChest: 0.12, neck: 0.045,
  Shoulder: 0.045, UpperArm: 0.045, LowerArm: 0.038, Hand: 0.035, UpperLeg: 0.07, LowerLeg: 0.055, Foot: 0.04, Toes: 0.03,
};
const HEAD_RADIUS = 0.1;

function radius(bone) {
  return RADII[bone] ?? RADII[bone.replace(/^(left|right)/, "")] ?? 0.03;
}

/** A glTF file's bytes parsed with the given three-vrm loader plugins. */
function parse(buffer, plugin) {
  const loader = new GLTFLoader();
  loader.register(plugin);
  return new Promise((resolve, reject) => loader.parse(buffer, "", resolve, reject));
}

/** A .vrma's bytes -> {animation: three-vrm's VRMAnimation, gltf}. */
export async function parseVRMAnimation(buffer) {
  const gltf = await parse(buffer, (parser) => new VRMAnimationLoaderPlugin(parser));
  const animation = gltf.userData.vrmAnimations?.[0];
  if (!animation) throw new Error("the file holds no VRM Animation");
  return { animation, gltf };
}

/** A .vrm's bytes -> three-vrm's VRM. */
export async function parseVRM(buffer) {
  const gltf = await parse(buffer, (parser) => new VRMLoaderPlugin(parser, { autoUpdateHumanBones: true }));
  if (!gltf.userData.vrm) throw new Error("the file is not a VRM");
  return gltf.userData.vrm;
}

/** The rest skeleton of a parsed .vrma as bones: {bones: {vrmName: Bone}, root: Bone}. */
function restBones(gltf) {
  const humanBones = gltf.parser.json.extensions.VRMC_vrm_animation.humanoid.humanBones;
  const nameOf = new Map(Object.entries(humanBones).map(([name, { node }]) => [node, name]));
  const bones = {};
  let root = null;
  const visit = (object, parent) => {
    const node = gltf.parser.associations.get(object)?.nodes;
    const name = nameOf.get(node);
    let next = parent;
    if (name) {
      const bone = new Bone();
      bone.name = name; // unique: three-vrm names its normalized bones after the raw ones
      bone.position.copy(object.position);
      bone.quaternion.copy(object.quaternion);
      if (parent) parent.add(bone);
      else root = bone;
      bones[name] = bone;
      next = bone;
    }
    object.children.forEach((child) => visit(child, next));
  };
  visit(gltf.scene, null);
  return { bones, root };
}

/** One mesh piece (not indexed, so all pieces merge), every vertex bound to bone `index` alone. */
function piece(geometry, index) {
  const flat = geometry.toNonIndexed();
  const count = flat.attributes.position.count;
  const indices = new Uint16Array(count * 4);
  const weights = new Float32Array(count * 4);
  for (let v = 0; v < count; v++) {
    indices[v * 4] = index;
    weights[v * 4] = 1;
  }
  flat.setAttribute("skinIndex", new Uint16BufferAttribute(indices, 4));
  flat.setAttribute("skinWeight", new Float32BufferAttribute(weights, 4));
  return flat;
}

/** A capsule from a to b (world positions of the rest pose). */
function capsule(a, b, r) {
  const direction = new Vector3().subVectors(b, a);
  const length = direction.length();
  const geometry = new CapsuleGeometry(r, Math.max(length - 2 * r, 1e-3), 4, 10);
  geometry.applyQuaternion(new Quaternion().setFromUnitVectors(UP, direction.normalize()));
  const middle = new Vector3().addVectors(a, b).multiplyScalar(0.5);
  geometry.translate(middle.x, middle.y, middle.z);
  return geometry;
}

/**
 * A skinned mannequin as a VRM 1.0 humanoid (VRMCore), from the rest skeleton of a parsed .vrma:
 * a capsule from each bone to each child, a sphere for the head, short capsules for hands and toes.
 */
export function buildMannequin(gltf, colour) {
  const { bones, root } = restBones(gltf);
  const list = Object.values(bones);
  root.updateMatrixWorld(true);
  const world = (bone) => bone.getWorldPosition(new Vector3());
  const pieces = [];
  list.forEach((bone, index) => {
    const from = world(bone);
    const children = bone.children.filter((c) => c.isBone);
    for (const child of children) pieces.push(piece(capsule(from, world(child), radius(bone.name)), index));
    if (bone.name === "head") {
      const head = new SphereGeometry(HEAD_RADIUS, 16, 12);
      head.translate(from.x, from.y + HEAD_RADIUS * 0.9, from.z);
      pieces.push(piece(head, index));
    } else if (!children.length && bone.parent?.isBone) { // a hand or toes: onwards along the parent's bone
      const onwards = new Vector3().subVectors(from, world(bone.parent)).normalize().multiplyScalar(0.08).add(from);
      pieces.push(piece(capsule(from, onwards, radius(bone.name)), index));
    }
  });
  const mesh = new SkinnedMesh(mergeGeometries(pieces), new MeshStandardMaterial({ color: colour, roughness: 0.7 }));
  mesh.add(root);
  mesh.updateMatrixWorld(true);
  mesh.bind(new Skeleton(list)); // the rest pose is the bind pose
  const scene = new Group();
  scene.add(mesh);
  scene.updateMatrixWorld(true);
  const humanoid = new VRMHumanoid(Object.fromEntries(Object.entries(bones).map(([name, node]) => [name, { node }])));
  scene.add(humanoid.normalizedHumanBonesRoot);
  return new VRMCore({ scene, humanoid, meta: { metaVersion: "1", name: "BodyFormer mannequin", authors: ["BodyFormer"] } });
}

/** A VRM playing one VRM Animation: showTime(t) poses it at t seconds (held at the ends). */
export class AvatarPlayer {
  constructor(vrm, animation) {
    this.vrm = vrm;
    this.mixer = new AnimationMixer(vrm.scene);
    const action = this.mixer.clipAction(createVRMAnimationClip(animation, vrm));
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    this.duration = animation.duration;
  }

  showTime(seconds) {
    this.mixer.setTime(Math.max(0, Math.min(seconds, this.duration)));
    this.vrm.update(0);
    this.vrm.scene.updateMatrixWorld(true);
  }

  /** World positions [bones][3] of the named humanoid bones (the raw, skinned ones), in metres of the VRM's own frame. */
  bonePositions(names) {
    const origin = this.vrm.scene.getWorldPosition(new Vector3());
    const scale = this.vrm.scene.getWorldScale(new Vector3()).x;
    return names.map((name) => this.vrm.humanoid.getRawBoneNode(name).getWorldPosition(new Vector3())
      .sub(origin).divideScalar(scale).toArray());
  }
}

const STANDING_METRES = 1.7; // your character is shown this tall, whatever its file's units

/** Your character's GLB answer (your file with one animation a sample) -> a player per animation, each its own
 *  copy of the character, scaled to stand STANDING_METRES tall on the floor; the view's avatar interface
 *  (vrm.scene, showTime, nodePositions). */
export async function userAvatarPlayers(buffer) {
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
  const box = new Box3().setFromObject(gltf.scene);
  const scale = STANDING_METRES / Math.max(box.max.y - box.min.y, 1e-6);
  return gltf.animations.map((clip) => {
    const character = cloneSkinned(gltf.scene);
    const scene = new Group();
    character.scale.setScalar(scale);
    character.position.set(-(box.min.x + box.max.x) / 2 * scale, -box.min.y * scale, -(box.min.z + box.max.z) / 2 * scale);
    scene.add(character);
    const mixer = new AnimationMixer(character);
    const action = mixer.clipAction(clip);
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    return {
      vrm: { scene },
      name: clip.name,
      showTime(seconds) {
        mixer.setTime(Math.max(0, Math.min(seconds, clip.duration)));
        scene.updateMatrixWorld(true);
      },
      /** World positions [nodes][3] of the named nodes in the file's own frame and units. */
      nodePositions(names) {
        const inverse = character.matrixWorld.clone().invert();
        return names.map((name) => character.getObjectByName(name).getWorldPosition(new Vector3()).applyMatrix4(inverse).toArray());
      },
    };
  });
}

/** The poses of a VRM (.vrm bytes) playing a .vrma (bytes) at the given times: [time][bone][xyz]. */
export async function posesOnVRM(vrmBuffer, vrmaBuffer, names, times) {
  const vrm = await parseVRM(vrmBuffer);
  const { animation } = await parseVRMAnimation(vrmaBuffer);
  const player = new AvatarPlayer(vrm, animation);
  return times.map((t) => {
    player.showTime(t);
    return player.bonePositions(names);
  });
}

/** three.js's GLTFLoader on a GLB: each animation played with an AnimationMixer, the named nodes'
 *  world positions at the given times: {names: [animation name], poses: [animation][time][node][xyz]}. */
export async function posesOfGLB(buffer, nodes, times) {
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
  const objects = nodes.map((name) => gltf.scene.getObjectByName(name));
  const poses = gltf.animations.map((clip) => {
    const mixer = new AnimationMixer(gltf.scene);
    const action = mixer.clipAction(clip);
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    const frames = times.map((t) => {
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      return objects.map((o) => o.getWorldPosition(new Vector3()).toArray());
    });
    mixer.stopAllAction();
    return frames;
  });
  return { names: gltf.animations.map((a) => a.name), bones: objects.map((o) => o.isBone === true), poses };
}
