# Sourced by the tests that run the workflow in a copy of the source tree, so the checkout's
# figures/, results/ and paper/ stay as they are:  checkout_copy ROOT WORK BUILD
# copies the tracked and untracked-but-not-ignored files (what a clean clone plus local edits
# holds) from ROOT into a fresh WORK and links WORK/build to BUILD.
checkout_copy() {
  local root=$1 work=$2 build=$3
  rm -rf "$work"
  mkdir -p "$work"
  (cd "$root" && git ls-files -z --cached --others --exclude-standard) |
    (cd "$root" && tar --null -T - -cf - 2>/dev/null) | tar -xf - -C "$work"
  ln -s "$build" "$work/build"
}
