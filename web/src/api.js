// The REST API of the service (DESIGN.md, "REST"): the only thing this page talks to.

/** An answer that is not 2xx, with the service's {"error", "detail", "field"} body when it sent one. */
export class ApiError extends Error {
  constructor(status, body, fallback) {
    const detail = body && body.detail ? body.detail : fallback;
    super(detail);
    this.status = status;
    this.error = (body && body.error) || "http_error";
    this.detail = detail;
    this.field = (body && body.field) || null;
  }

  /** One readable line or two for the page. */
  describe() {
    const where = this.field ? ` (field: ${this.field})` : "";
    const kind = this.status ? `HTTP ${this.status} ${this.error}` : this.error;
    return `The server refused the request: ${this.detail}${where}\n[${kind}]`;
  }
}

async function check(response) {
  if (response.ok) return response;
  let body = null;
  const text = await response.text();
  try {
    body = JSON.parse(text);
  } catch {
    body = null;
  }
  throw new ApiError(response.status, body, text.trim() || response.statusText || "no detail");
}

async function send(url, options) {
  let response;
  try {
    response = await fetch(url, options);
  } catch (cause) {
    const error = new ApiError(0, { error: "network_error", detail: `could not reach the service (${cause.message})` });
    throw error;
  }
  return check(response);
}

/** GET /v1/models -> [{name, version, ready, is_default, fps, joints, parents, limits, ...}] */
export async function listModels() {
  const answer = await (await send("/v1/models")).json();
  return answer.models;
}

/** GET /v1/models/{model} */
export async function getModel(model) {
  return (await send(`/v1/models/${encodeURIComponent(model)}`)).json();
}

/**
 * POST /v1/models/{model}/generate, multipart.
 * request: {model, audio: Blob, audioName, words: Blob|null, wordsName, transcript: string|null, numSamples,
 *           seed, temperature, avatar: Blob|undefined (your character), avatarName,
 *           style: string|undefined, styleReference: Blob|undefined (a BVH), continueFrom: string|undefined}
 * format "json" answers the parsed JSON; "bvh", "glb" and "vrma" answer {text|blob, filename}
 * (text for one BVH; a blob for glTF files and zips).
 */
export async function generate(request, format = "json") {
  const form = new FormData();
  form.append("audio", request.audio, request.audioName || "speech.wav");
  if (request.words) form.append("words", request.words, request.wordsName || "words.json");
  if (request.transcript) form.append("transcript", request.transcript);
  if (request.avatar) form.append("avatar", request.avatar, request.avatarName || "avatar.glb");
  form.append("num_samples", String(request.numSamples));
  if (request.seed !== null && request.seed !== undefined && request.seed !== "") form.append("seed", String(request.seed));
  if (request.temperature !== undefined && request.temperature !== "") form.append("temperature", String(request.temperature));
  if (request.style) form.append("style", request.style);
  if (request.styleReference) form.append("style_reference", request.styleReference, "style.bvh");
  if (request.continueFrom) form.append("continue_from", request.continueFrom);
  form.append("format", format);
  const response = await send(`/v1/models/${encodeURIComponent(request.model)}/generate`, { method: "POST", body: form });
  if (format === "json") return response.json();
  const filename = /filename="([^"]+)"/.exec(response.headers.get("content-disposition") || "")?.[1] || "motion.bvh";
  const type = response.headers.get("content-type") || "";
  if (type.startsWith("application/zip") || type.startsWith("model/")) return { blob: await response.blob(), filename };
  return { text: await response.text(), filename };
}
