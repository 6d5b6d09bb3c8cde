// The page's side of the worker protocol (see worker.js): one job at a time, each a Promise;
// progress reaches a callback; cancel() terminates the worker (the only way to stop a
// synchronous wasm call). A worker is started on demand, so after a cancel, a trap or a failed
// start the next job gets a fresh one.
export class RemeshClient {
  constructor() {
    this.jobId = 0;
    this.current = null;
    this.worker = null;
    this.ensureWorker(); // start loading the wasm before the first job
  }

  ensureWorker() {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    worker.onmessage = ({ data }) => this.receive(data);
    worker.onerror = (event) => {
      event.preventDefault();
      this.discard(worker);
      this.finish(null, Object.assign(new Error(event.message || 'the worker failed'), { code: 'Worker' }));
    };
    this.worker = worker;
    return worker;
  }

  discard(worker = this.worker) {
    worker?.terminate();
    if (this.worker === worker) this.worker = null;
  }

  get busy() {
    return this.current !== null;
  }

  /** Parses and validates a mesh file; resolves to `{ vertices, faces, description, canRemesh, features }`. */
  load(name, bytes, maxInputVertices, featureAngle) {
    return this.send({ type: 'load', name, bytes, maxInputVertices, featureAngle }, [bytes]);
  }

  /** The input's features at `featureAngle` degrees; resolves to `{ features }`. */
  features(vertices, faces, featureAngle, featureEdges) {
    return this.send({ type: 'features', vertices, faces, featureAngle, featureEdges }, []);
  }

  /** Remeshes; resolves to `{ vertices, faces, report, description, obj, seconds }` (and `verification` when `verify`). */
  remesh(vertices, faces, lambda, maxVertices, onProgress, density = {}, fillHoles = false, verify = false) {
    // Copies, not transfers: the page keeps the input for the next run.
    const message = { type: 'remesh', vertices, faces, lambda, maxVertices, density, fillHoles, verify };
    return this.send(message, [], onProgress);
  }

  /** The bytes of a mesh as `format` ('obj', 'stl', 'ply', 'off'); resolves to `{ bytes, format }`. */
  write(vertices, faces, format) {
    return this.send({ type: 'write', vertices, faces, format }, []);
  }

  /** Stops the running job; its Promise rejects with code 'Cancelled'. */
  cancel() {
    if (!this.current) return;
    this.discard();
    this.finish(null, Object.assign(new Error('cancelled'), { code: 'Cancelled' }));
    this.ensureWorker();
  }

  send(message, transfer, onProgress = () => {}) {
    if (this.current) return Promise.reject(Object.assign(new Error('another job is still running'), { code: 'Busy' }));
    const job = ++this.jobId;
    return new Promise((resolve, reject) => {
      this.current = { job, resolve, reject, onProgress };
      this.ensureWorker().postMessage({ ...message, job }, transfer);
    });
  }

  receive(data) {
    const current = this.current;
    if (!current || data.job !== current.job) return; // an answer of a cancelled job
    if (data.type === 'progress') current.onProgress(data);
    else if (data.type === 'error') {
      this.finish(null, Object.assign(new Error(data.message), { code: data.code }));
      // After a trap the wasm instance may be broken: the next job gets a fresh one.
      if (data.code === 'Panic') this.discard();
    } else {
      this.finish(data, null);
    }
  }

  finish(result, error) {
    const current = this.current;
    this.current = null;
    if (!current) return;
    if (error) current.reject(error);
    else current.resolve(result);
  }
}
