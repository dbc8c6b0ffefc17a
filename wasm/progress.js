// The progress-and-cancel callback the core's builds take: it calls the caller's onProgress and
// answers whether to go on (false once the signal is aborted). A callback that throws must not
// unwind through the native build (it would leak and leave the module inconsistent): its error is
// kept, the build is cancelled, and the caller rethrows it (thrown()).
export function progressCallback(o) {
  let kept = null;
  const make = (detail) =>
    o.onProgress || o.signal
      ? (round, count) => {
          try {
            if (detail) o.onProgress?.(round, count, detail());
            else o.onProgress?.(round, count);
          } catch (error) {
            kept = { error };
            return false;
          }
          return !o.signal?.aborted;
        }
      : null;
  return { make, thrown: () => kept };
}
