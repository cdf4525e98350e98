// The skeleton of a BVH file: joint names, parents, each joint's translation and end sites.
// The JSON answer has rotations only; the rest offsets come from a BVH answer's HIERARCHY.

/**
 * Parse a BVH text's hierarchy and its first frame.
 * Returns {names, parents, offsets: [[x,y,z]], translations: [[x,y,z]], endSites: [{parent, offset}]}.
 * `translations` is what forward kinematics uses: a joint's position channels in the first
 * frame where it has them (the root's place, and Bandai-style per-joint translations), else its OFFSET.
 */
export function parseBvh(text) {
  const tokens = text.split(/\s+/).filter(Boolean);
  let i = 0;
  const names = [], parents = [], offsets = [], channels = [], endSites = [];
  const stack = [];
  let pending = null; // {name, endSite}
  if (tokens[i++] !== "HIERARCHY") throw new Error("not a BVH file: no HIERARCHY");
  while (i < tokens.length && tokens[i] !== "MOTION") {
    const token = tokens[i++];
    if (token === "ROOT" || token === "JOINT") {
      pending = { name: tokens[i++], endSite: false };
    } else if (token === "End") {
      i++; // "Site"
      pending = { endSite: true };
    } else if (token === "{") {
      const parent = stack.length ? stack[stack.length - 1] : -1;
      if (pending.endSite) {
        endSites.push({ parent, offset: [0, 0, 0] });
        stack.push({ endSite: endSites.length - 1, parent });
      } else {
        names.push(pending.name);
        parents.push(parent === -1 ? -1 : parent.joint);
        offsets.push([0, 0, 0]);
        channels.push([]);
        stack.push({ joint: names.length - 1 });
      }
    } else if (token === "}") {
      stack.pop();
    } else if (token === "OFFSET") {
      const offset = [0, 1, 2].map((k) => parseFloat(tokens[i + k]));
      i += 3;
      const top = stack[stack.length - 1];
      if (top.endSite !== undefined) endSites[top.endSite].offset = offset;
      else offsets[top.joint] = offset;
    } else if (token === "CHANNELS") {
      const count = parseInt(tokens[i++], 10);
      channels[stack[stack.length - 1].joint] = tokens.slice(i, i + count);
      i += count;
    }
  }
  for (const site of endSites) site.parent = site.parent === -1 ? -1 : site.parent.joint;
  const translations = offsets.map((o) => o.slice());
  // MOTION / Frames: n / Frame Time: t / values...
  const motion = tokens.indexOf("MOTION", i);
  if (motion >= 0) {
    const time = tokens.indexOf("Time:", motion);
    let v = time + 2;
    const axis = { Xposition: 0, Yposition: 1, Zposition: 2 };
    if (time >= 0 && v < tokens.length) {
      channels.forEach((list, joint) => {
        const hasPosition = list.some((c) => c in axis);
        for (const c of list) {
          const value = parseFloat(tokens[v++]);
          if (c in axis && hasPosition) translations[joint][axis[c]] = value;
        }
      });
    }
  }
  return { names, parents, offsets, translations, endSites };
}
