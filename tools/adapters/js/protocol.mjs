// The quatref subject protocol (tools/PROTOCOL.md) for node adapters: C99 hex
// floats both ways, request parsing, and the serve loop. An adapter supplies
// only its greeting and its table of operations.
import * as readline from "node:readline";

// ---- C99 hexadecimal floating point (the protocol's numbers) -------------------

export function parseHex(s) {
  const m = /^([+-]?)(?:(inf|infinity|nan)|0[xX]([0-9a-fA-F]*)(?:\.([0-9a-fA-F]*))?[pP]([+-]?\d+))$/i.exec(s);
  if (!m || (m[3] === undefined && m[2] === undefined)) throw new Error(`not a hex float: "${s}"`);
  const neg = m[1] === "-";
  if (m[2] !== undefined) {
    if (m[2].toLowerCase() === "nan") return NaN;
    return neg ? -Infinity : Infinity;
  }
  const ip = m[3] || "", fp = m[4] || "";
  if (ip.length + fp.length === 0) throw new Error(`not a hex float: "${s}"`);
  const mant = BigInt("0x" + (ip + fp || "0"));
  let e = parseInt(m[5], 10) - 4 * fp.length;
  let v;
  if (mant === 0n) v = 0;
  else {
    const bits = mant.toString(2).length;
    // x in [1, 2) exactly (the checker sends at most 53 significant bits), value x 2^E
    const x = Number(mant) / 2 ** (bits - 1);
    const E = e + bits - 1;
    if (E > 1023) v = Infinity;
    else if (E >= -1022) v = x * 2 ** E;
    else if (E < -1100) v = 0;
    else v = (x * 2 ** (E + 1074)) * 2 ** -1074;  // one rounding into the subnormals
  }
  return neg ? -v : v;
}

export function formatHex(x) {
  if (Number.isNaN(x)) return "nan";
  if (x === Infinity) return "inf";
  if (x === -Infinity) return "-inf";
  const dv = new DataView(new ArrayBuffer(8));
  dv.setFloat64(0, x);
  const hi = dv.getUint32(0), lo = dv.getUint32(4);
  const sign = hi >>> 31 ? "-" : "";
  const bexp = (hi >>> 20) & 0x7ff;
  const frac = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  if (bexp === 0 && frac === 0n) return sign + "0x0p+0";
  let digits = frac.toString(16).padStart(13, "0").replace(/0+$/, "");
  const lead = bexp === 0 ? "0" : "1";
  const e = bexp === 0 ? -1022 : bexp - 1023;
  return `${sign}0x${lead}${digits ? "." + digits : ""}p${e < 0 ? "-" : "+"}${Math.abs(e)}`;
}

// ---- one request: "op hex hex ..." -> "ok hex ..." | "error ..." | "unsupported" ---

export function answer(OPERATIONS, line) {
  const words = line.split(" ").filter((w) => w.length > 0);
  const op = words[0];
  if (!Object.hasOwn(OPERATIONS, op)) return "unsupported";
  const [sizes, fn] = OPERATIONS[op];
  let nums;
  try {
    nums = words.slice(1).map(parseHex);
  } catch (e) {
    return "error malformed request: " + e.message;
  }
  const need = sizes.reduce((s, n) => s + n, 0);
  if (nums.length !== need) return `error malformed request: ${op} takes ${need} numbers, got ${nums.length}`;
  const inputs = [];
  let k = 0;
  for (const n of sizes) { inputs.push(nums.slice(k, k + n)); k += n; }
  try {
    return "ok " + fn(...inputs).map(formatHex).join(" ");
  } catch (e) {
    return "error " + String(e && e.message ? e.message : e).replace(/\s+/g, " ");
  }
}

/// Serves requests on stdin until "quit" or end of input. `hello` is the
/// greeting's text after "hello "; `operations` maps a name to [input sizes,
/// function of the inputs returning the output numbers].
export async function serve(hello, operations) {
  const rl = readline.createInterface({ input: process.stdin, crlfDelay: Infinity, terminal: false });
  for await (const raw of rl) {
    const line = raw.replace(/\r$/, "").trim();
    if (line.startsWith("quatref-protocol")) process.stdout.write(`hello ${hello}\n`);
    else if (line === "quit") break;
    else if (line) process.stdout.write(answer(operations, line) + "\n");
  }
  rl.close();
  process.stdin.destroy();
}
