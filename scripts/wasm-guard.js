
// ---- Appended to wasm-bindgen's glue by scripts/build-wasm.sh (from scripts/wasm-guard.js).
// Calls on a freed object. wasm-bindgen keeps an object's Rust pointer in `this.__wbg_ptr`
// and sets it to 0 in free(); a member used after that reaches Rust with a null pointer,
// which throws "null pointer passed to rust" — true, but it names neither the object nor
// the call. This wraps every member of an exported class (methods, getters, setters, from
// its prototype, so a new one is covered without a list) to throw
// `Error("kiretsu: Fracture.step() called after free()")` instead, and makes free() and
// [Symbol.dispose]() of a freed object do nothing. A member called on something that is
// not such an object (a method taken off its object: `const { step } = f; step()`) says so.
// The cost is one property read and one test per call; the members' behaviour and
// declared types (kiretsu.d.ts) are unchanged.
function kiretsuGuard(cls) {
  const proto = cls.prototype;
  const misuse = (self, member) => new Error(self instanceof cls
    ? `kiretsu: ${cls.name}.${member} after free()`
    : `kiretsu: ${cls.name}.${member} on ${self === undefined ? 'undefined' : `something that is not a ${cls.name}`}` +
      ' (a method taken off its object?)');
  const rawFree = proto.free;
  const guardedFree = function free() {
    if (this?.__wbg_ptr) return rawFree.call(this);
    if (!(this instanceof cls)) throw misuse(this, 'free() called');
  };
  for (const key of Reflect.ownKeys(proto)) {
    if (key === 'constructor' || key === '__destroy_into_raw') continue;
    const d = Object.getOwnPropertyDescriptor(proto, key);
    const label = typeof key === 'symbol' ? `[${key.description}]` : key;
    if (d.value === rawFree) {
      d.value = guardedFree; // free() and [Symbol.dispose]() (the same function)
    } else if (typeof d.value === 'function') {
      const f = d.value;
      d.value = { [key](...args) {
        if (!this?.__wbg_ptr) throw misuse(this, `${label}() called`);
        return f.apply(this, args);
      } }[key];
    } else {
      const { get, set } = d;
      if (get) d.get = function () {
        if (!this?.__wbg_ptr) throw misuse(this, `${label} read`);
        return get.call(this);
      };
      if (set) d.set = function (v) {
        if (!this?.__wbg_ptr) throw misuse(this, `${label} set`);
        set.call(this, v);
      };
    }
    Object.defineProperty(proto, key, d);
  }
}
