#!/usr/bin/env bash
# autonomy/ is the stack that would fly: it must not include the simulator, mujoco or GL.
set -u
root=$1
leaks=$(grep -rnE '#[[:space:]]*include[[:space:]]*[<"](mujoco/|GL/|osmesa|sim/|render/|worlds/)' \
  "$root/autonomy")
if [ -n "$leaks" ]; then
  echo "autonomy/ includes simulator or GL headers:"
  echo "$leaks"
  exit 1
fi
echo "autonomy/: $(find "$root/autonomy" -name '*.h' -o -name '*.cc' | wc -l) files, no simulator includes"
