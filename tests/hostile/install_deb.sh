# `cpack -G DEB` makes a package holding /usr/bin/sheen and the data under
# /usr/share/sheen, depending on Mesa's EGL vendor library and drivers (the
# listed Depends). Without dpkg-shlibdeps: it takes 2 s of CPU and half a
# minute on a loaded 2-core machine (the computed Depends: docs/install.md).
. "$(dirname "$0")/lib/hostile.bash"
cpack -G DEB --config "$(dirname "$SHEEN")/CPackConfig.cmake" -B "$WORK/pkg" -D CPACK_DEBIAN_PACKAGE_SHLIBDEPS=OFF \
  >"$WORK/cpack.out" 2>&1 ||
  { tail -5 "$WORK/cpack.out" >&2; fail "cpack -G DEB failed"; }
deb=$(ls "$WORK"/pkg/sheen_*.deb) || fail "no sheen_*.deb in $WORK/pkg"
dpkg-deb -c "$deb" >"$WORK/contents"
for f in ./usr/bin/sheen ./usr/share/sheen/golden/tasks/00_red.png ./usr/share/sheen/scenes/tasks/00_red.json \
         ./usr/share/sheen/glsl/torus.vert ./usr/share/sheen/rubric/cs354.json ./usr/share/sheen/cmake/sheenConfig.cmake; do
  grep -q " $f\$" "$WORK/contents" || fail "$deb lacks $f"
done
depends=$(dpkg-deb -f "$deb" Depends)
for p in libegl-mesa0 libgl1-mesa-dri; do
  grep -q "$p" <<<"$depends" || fail "Depends lacks $p: $depends"
done
pass
