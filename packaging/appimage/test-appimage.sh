#!/usr/bin/env bash
# CI check of HexaMill-<arch>.AppImage (CTest: packaging.appimage). Checks the type-2 format,
# the bundled tree and the host libraries left out, then runs the image from a folder whose path
# contains spaces, with a clean environment (env -i: no LD_LIBRARY_PATH, no QT_* variables), so
# what runs is the bundle, not the build tree: extract-and-run, --appimage-extract, the GUI under
# Xvfb, the runtime's contract (environment, arguments, exit status) and, where this machine can
# mount FUSE file systems, the mounted mode (skipped cleanly where it cannot).
# Usage: test-appimage.sh PATH/TO/HexaMill-x86_64.AppImage
set -euo pipefail

image=${1:?usage: test-appimage.sh HexaMill-<arch>.AppImage}
[[ -f $image ]] || { echo "test-appimage: no image at $image" >&2; exit 1; }
image=$(readlink -f "$image")
name=${image##*/}

step() { printf '\n== %s\n' "$*"; }
ok() { printf '   ok: %s\n' "$*"; }
note() { printf '   note: %s\n' "$*"; }
fail() { printf '   FAIL: %s\n' "$*" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/hexamill appimage test.XXXXXX")
pids=()
cleanup() {
    local p m
    for p in "${pids[@]}"; do
        kill -TERM -- "-$p" 2>/dev/null || kill -TERM "$p" 2>/dev/null || true
    done
    for m in "$work"/tmp/.mount_*; do
        [[ -d $m ]] || continue
        fusermount3 -u -z "$m" 2>/dev/null || umount -l "$m" 2>/dev/null || true
    done
    rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$work/home" "$work/tmp"
# The clean environment every run gets. TMPDIR also has spaces: mount points and extracted
# folders are created there.
clean_env=(env -i "PATH=/usr/local/bin:/usr/bin:/bin" "HOME=$work/home" "TMPDIR=$work/tmp")

# ---------------------------------------------------------------------------------------------
step "format"
[[ $(od -An -c -N4 "$image" | tr -d ' ') == '177ELF' ]] || fail "not an ELF file"
magic=$(od -An -tx1 -j8 -N3 "$image" | tr -d ' \n')
[[ $magic == 414902 ]] || fail "bytes 8..10 are $magic, not 41 49 02 (AI\\x02)"
ok "ELF with the AppImage type-2 magic AI\\x02 at offset 8"
type=$(readelf -h "$image" | awk -F: '/^ *Type:/ {print $2}' | awk '{print $1}')
[[ $type == EXEC || $type == DYN ]] || fail "ELF type is '$type', not an executable"
ok "ELF type $type ($(readelf -h "$image" | awk -F: '/Machine:/ {gsub(/^ +/, "", $2); print $2}'))"

# Where the ELF ends, from its headers, independently of the runtime.
shoff=$(readelf -h "$image" | awk -F: '/Start of section headers/ {print $2+0}')
shentsize=$(readelf -h "$image" | awk -F: '/Size of section headers/ {print $2+0}')
shnum=$(readelf -h "$image" | awk -F: '/Number of section headers/ {print $2+0}')
elf_end=$((shoff + shentsize * shnum))
while read -r sec_type sec_off sec_size; do
    [[ $sec_type == NOBITS ]] && continue
    end=$((16#$sec_off + 16#$sec_size))
    ((end > elf_end)) && elf_end=$end
done < <(readelf -S -W "$image" | awk '/^ *\[ *[0-9]+\]/ {
    sub(/^ *\[ *[0-9]+\] */, ""); if ($1 == "NULL") next; print $2, $4, $5 }')
offset=$("$image" --appimage-offset)
[[ $offset == "$elf_end" ]] || fail "--appimage-offset says $offset, the ELF headers say $elf_end"
[[ $(od -An -c -j "$offset" -N4 "$image" | tr -d ' ') == hsqs ]] || fail "no squashfs at $offset"
ok "--appimage-offset = $offset = end of the ELF; squashfs superblock there"
"$image" --appimage-version | grep -q 'AppImage runtime' || fail "--appimage-version"
"$image" --appimage-help | grep -q -- '--appimage-extract' || fail "--appimage-help"
ok "--appimage-version: $("$image" --appimage-version)"

# ---------------------------------------------------------------------------------------------
step "contents (unsquashfs -o $offset -l)"
listing=$(unsquashfs -o "$offset" -l "$image" | sed -n 's|^squashfs-root/||p')
expected=(
    AppRun hexamill.desktop hexamill.png .DirIcon
    usr/bin/hexamill usr/bin/qt.conf
    usr/lib/libQt6Core.so.6 usr/lib/libQt6Gui.so.6 usr/lib/libQt6Widgets.so.6
    usr/lib/libQt6XcbQpa.so.6 usr/lib/libQt63DRender.so.6
    usr/plugins/platforms/libqxcb.so usr/plugins/platforms/libqoffscreen.so
    usr/plugins/platforms/libqminimal.so
    usr/plugins/xcbglintegrations/libqxcb-glx-integration.so
    usr/plugins/imageformats/libqsvg.so usr/plugins/iconengines/libqsvgicon.so
    usr/plugins/platforminputcontexts/libcomposeplatforminputcontextplugin.so
    usr/plugins/renderers/libopenglrenderer.so usr/plugins/renderers/librhirenderer.so
    usr/share/applications/hexamill.desktop
    usr/share/metainfo/io.github.hexamill.HexaMill.metainfo.xml
    usr/share/mime/packages/hexamill-gcode.xml
    usr/share/icons/hicolor/scalable/apps/hexamill.svg
    usr/share/icons/hicolor/16x16/apps/hexamill.png
    usr/share/icons/hicolor/256x256/apps/hexamill.png
    usr/share/hexamill/machines/paper.json
    usr/share/qt6/translations/qtbase_de.qm
)
for f in "${expected[@]}"; do
    grep -qxF "$f" <<<"$listing" || fail "missing in the image: $f"
done
ok "${#expected[@]} expected paths present ($(wc -l <<<"$listing") entries in all)"
desktops=$(grep -c '^[^/]*\.desktop$' <<<"$listing" || true)
[[ $desktops == 1 ]] || fail "$desktops .desktop files at the root, want exactly 1"
ok "exactly one .desktop file at the root"
plugins=$(grep '^usr/plugins/.*\.so$' <<<"$listing" | sed 's|^usr/plugins/||' | tr '\n' ' ')
note "plugins: $plugins"

# Host libraries (PACKAGING.md) must not be bundled.
host_libs=(
    'ld-linux*' 'libc.so*' 'libm.so*' 'libdl.so*' 'libpthread.so*' 'librt.so*' 'libresolv.so*'
    'libnss_*' 'libutil.so*' 'libmvec.so*' 'libstdc++.so*' 'libgcc_s.so*'
    'libGL.so*' 'libEGL.so*' 'libGLX.so*' 'libGLdispatch.so*' 'libOpenGL.so*' 'libglapi.so*'
    'libdrm.so*' 'libgbm.so*' 'libxcb.so*' 'libX11.so*' 'libX11-xcb.so*' 'libxcb-dri2.so*'
    'libxcb-dri3.so*' 'libwayland-client.so*' 'libICE.so*' 'libSM.so*' 'libfontconfig.so*'
    'libfreetype.so*' 'libharfbuzz.so*' 'libasound.so*' 'libz.so*' 'libexpat.so*'
    'libgpg-error.so*' 'libusb-1.0.so*' 'libuuid.so*' 'libcom_err.so*' 'libjack.so*'
    'libpipewire*' 'libfribidi.so*' 'libgmp.so*'
)
while read -r lib; do
    for p in "${host_libs[@]}"; do
        # shellcheck disable=SC2053 # glob match on purpose
        [[ ${lib##*/} == $p ]] && fail "host library bundled: $lib"
    done
done < <(grep '^usr/lib/' <<<"$listing")
ok "no host library bundled ($(grep -c '^usr/lib/' <<<"$listing") libraries)"

# ---------------------------------------------------------------------------------------------
step "run from '$work' with env -i"
cp "$image" "$work/"
cd "$work"
app=./$name

out=$("${clean_env[@]}" APPIMAGE_EXTRACT_AND_RUN=1 "$app" --version)
[[ $out =~ ^hexamill\ [0-9]+\.[0-9]+\.[0-9]+ ]] || fail "--version printed '$out'"
ok "APPIMAGE_EXTRACT_AND_RUN=1 $name --version: $out"

out=$("${clean_env[@]}" APPIMAGE_EXTRACT_AND_RUN=1 "$app" ik 0 0 500 0 0 0)
[[ $(grep -o '500\.169878' <<<"$out" | wc -l) == 6 ]] || fail "ik 0 0 500 0 0 0 printed '$out'"
ok "ik 0 0 500 0 0 0: $out"

out=$("${clean_env[@]}" "$app" --appimage-offset)
[[ $out == "$offset" ]] || fail "--appimage-offset from the copy: '$out'"
ok "--appimage-offset: $out"
leftovers=$(find "$work/tmp" -mindepth 1 -maxdepth 1 | wc -l)
[[ $leftovers == 0 ]] || fail "extract-and-run left $leftovers entries in TMPDIR"
ok "extract-and-run removed its temporary folder"

step "--appimage-extract"
"${clean_env[@]}" "$app" --appimage-extract >/dev/null
[[ -L squashfs-root/AppRun && -x squashfs-root/usr/bin/hexamill ]] || fail "bad squashfs-root"
extracted=$(cd squashfs-root && find . -mindepth 1 | wc -l)
[[ $extracted == $(wc -l <<<"$listing") ]] \
    || fail "extracted $extracted entries, the image lists $(wc -l <<<"$listing")"
ok "extracted all $extracted entries to ./squashfs-root"
out=$("${clean_env[@]}" squashfs-root/AppRun --version)
[[ $out =~ ^hexamill ]] || fail "squashfs-root/AppRun --version printed '$out'"
ok "squashfs-root/AppRun --version: $out"

# Every ELF resolves, the Qt libraries from the bundle itself, and the RUNPATHs are relative.
root=$work/squashfs-root
while IFS= read -r -d '' f; do
    deps=$("${clean_env[@]}" ldd "$f" 2>&1 || true)
    grep -q 'not found' <<<"$deps" && fail "unresolved in ${f#"$root"/}: $(grep 'not found' <<<"$deps")"
    while IFS= read -r line; do
        [[ $line =~ ^[[:space:]]*(libQt6[^ ]*)\ =\>\ (.*)\ \(0x[0-9a-f]+\)$ ]] || continue
        [[ $(readlink -f "${BASH_REMATCH[2]}") == "$root/usr/lib/${BASH_REMATCH[1]}" ]] \
            || fail "${f#"$root"/} loads ${BASH_REMATCH[1]} from outside the bundle: $line"
    done <<<"$deps"
done < <(find "$root/usr" -type f \( -name '*.so*' -o -path '*/usr/bin/hexamill' \) -print0)
# shellcheck disable=SC2016 # a literal $ORIGIN
[[ $(readelf -d "$root/usr/bin/hexamill" | grep -E 'R(UN)?PATH') == *'[$ORIGIN/../lib]'* ]] \
    || fail "usr/bin/hexamill RUNPATH is not \$ORIGIN/../lib"
# shellcheck disable=SC2016 # a literal $ORIGIN
[[ $(readelf -d "$root/usr/plugins/platforms/libqxcb.so" | grep -E 'R(UN)?PATH') \
    == *'[$ORIGIN/../../lib]'* ]] || fail "plugin RUNPATH is not \$ORIGIN/../../lib"
ok "all bundled ELF files resolve; Qt comes from usr/lib; RUNPATHs are \$ORIGIN-relative"
grep -q '^Prefix *= *\.\./' "$root/usr/bin/qt.conf" || fail "usr/bin/qt.conf: Prefix"
grep -q '^Plugins *= *plugins' "$root/usr/bin/qt.conf" || fail "usr/bin/qt.conf: Plugins"
grep -q '^Translations *= *share/qt6/translations' "$root/usr/bin/qt.conf" \
    || fail "usr/bin/qt.conf: Translations"
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$root/hexamill.desktop" || fail "desktop-file-validate hexamill.desktop"
    ok "desktop-file-validate accepts the AppDir's hexamill.desktop"
fi
if command -v identify >/dev/null; then
    [[ $(identify -format '%m %wx%h' "$root/.DirIcon") == 'PNG 256x256' ]] || fail ".DirIcon"
    ok ".DirIcon is a 256x256 PNG"
fi

# ---------------------------------------------------------------------------------------------
step "Qt's translations: a standard dialog in German and Indonesian (offscreen)"
# --show-translations lists the translators installed and the buttons a QMessageBox shows.
show_translations() { # show_translations LANG [APPRUN]
    "${clean_env[@]}" QT_QPA_PLATFORM=offscreen "LANG=$1" "${2:-squashfs-root/AppRun}" \
        --show-translations 2>/dev/null
}
qm_de=$root/usr/share/qt6/translations/qtbase_de.qm
out=$(show_translations de_DE.UTF-8)
grep -qxF "translation: $qm_de" <<<"$out" || fail "German: qtbase_de.qm not loaded from the bundle: $out"
grep -qxF 'standard buttons: Speichern | Verwerfen | Abbrechen' <<<"$out" \
    || fail "German: the standard buttons are not translated: $out"
ok "German: $(grep '^standard buttons' <<<"$out"), from usr/share/qt6/translations/qtbase_de.qm"
out=$(show_translations id_ID.UTF-8)
grep -qxF 'standard buttons: Simpan | Buang | Batal' <<<"$out" \
    || fail "Indonesian: the standard buttons are not translated: $out"
ok "Indonesian: $(grep '^standard buttons' <<<"$out") (HexaMill's own catalogue)"
# A relocated bundle whose qt.conf does not name the folder: HexaMill finds it itself.
cp -a squashfs-root relocated
sed -i '/^Translations/d' relocated/usr/bin/qt.conf
out=$(show_translations de_DE.UTF-8 relocated/AppRun)
grep -qxF "translation: $work/relocated/usr/share/qt6/translations/qtbase_de.qm" <<<"$out" \
    || fail "without qt.conf's Translations, qtbase_de.qm was not found: $out"
rm -rf relocated
ok "without qt.conf's Translations line, qtbase_de.qm is still found beside the executable"

# ---------------------------------------------------------------------------------------------
step "validate (if this build has it)"
examples=()
for f in "$root"/usr/share/hexamill/examples/*; do
    [[ -f $f ]] && examples+=("$f")
done
if ! "${clean_env[@]}" squashfs-root/AppRun --help | grep -q '^ *hexamill validate'; then
    note "--help lists no validate command: skipped"
elif ((${#examples[@]} == 0)); then
    note "no example programs in usr/share/hexamill/examples: skipped"
else
    for f in "${examples[@]}"; do
        rc=0
        # No DISPLAY: were validate not a headless command yet, the GUI would fail at once.
        timeout 60 "${clean_env[@]}" APPIMAGE_EXTRACT_AND_RUN=1 "$app" validate "$f" \
            >validate.out 2>validate.err || rc=$?
        if ((rc > 1)) && grep -q -E 'qt\.qpa|platform plugin|could not connect to display' \
            validate.err; then
            note "validate is not a headless command in this build yet (the GUI started): skipped"
            break
        fi
        ((rc <= 1)) || fail "validate ${f##*/} exited $rc: $(head -5 validate.err)"
        ok "validate ${f##*/}: exit $rc ($(wc -l <validate.out) diagnostic lines)"
    done
fi

# ---------------------------------------------------------------------------------------------
step "GUI under Xvfb (QT_QPA_PLATFORM=xcb)"
start_gui() { # start_gui LOG [VAR=VALUE...]: the GUI in its own process group; sets gui_pid
    local log=$1
    shift
    # xvfb-run cannot cope with spaces in its own TMPDIR; the application gets ours.
    setsid "${clean_env[@]}" TMPDIR=/tmp xvfb-run -a \
        env "TMPDIR=$work/tmp" QT_QPA_PLATFORM=xcb APPIMAGE_EXTRACT_AND_RUN=1 "$@" "$app" \
        >"$log" 2>&1 &
    gui_pid=$!
    pids+=("$gui_pid")
}
stop_gui() {
    kill -TERM -- "-$gui_pid" 2>/dev/null || true
    for _ in $(seq 50); do # until every process of the group has gone
        pgrep -g "$gui_pid" >/dev/null || break
        sleep 0.1
    done
    kill -KILL -- "-$gui_pid" 2>/dev/null || true
    wait "$gui_pid" 2>/dev/null || true
}
if ! command -v xvfb-run >/dev/null || ! command -v xauth >/dev/null; then
    note "xvfb-run or xauth missing: skipped"
else
    # QT_DEBUG_PLUGINS=1: the log shows every plugin folder searched and library loaded.
    start_gui gui.log QT_DEBUG_PLUGINS=1
    alive=1
    for _ in $(seq 50); do
        sleep 0.1
        kill -0 "$gui_pid" 2>/dev/null || { alive=0; break; }
    done
    if ((alive)) && ! pgrep -g "$gui_pid" -x AppRun >/dev/null; then
        alive=0
    fi
    stop_gui
    problem=''
    if ((!alive)); then
        problem="the GUI did not keep running for 5 s under Xvfb"
    elif grep -q -E 'Unable to find renderer plugin|Could not (find|load) the Qt platform plugin' \
        gui.log; then
        problem="Qt could not load a plugin"
    elif ! grep -q "\"$work/tmp/appimage_extracted_[^/]*/usr/plugins/platforms/libqxcb.so\" loaded" \
        gui.log; then
        problem="the xcb platform plugin was not loaded from the bundle"
    elif outside=$(grep -E '^qt\.core\.library: "/[^"]*" loaded library' gui.log \
        | grep -v -F "\"$work/tmp/appimage_extracted_"); then
        problem="libraries loaded from outside the bundle: $outside"
    fi
    if [[ -n $problem ]]; then
        echo "--- GUI output (QT_DEBUG_PLUGINS=1), last 60 lines:" >&2
        tail -n 60 gui.log >&2
        fail "$problem"
    fi
    ok "the GUI ran for 5 s under Xvfb and was stopped"
    for _ in $(seq 30); do
        [[ -z $(find "$work/tmp" -mindepth 1 -maxdepth 1 -name 'appimage_extracted_*') ]] && break
        sleep 0.1
    done
    [[ -z $(find "$work/tmp" -mindepth 1 -maxdepth 1 -name 'appimage_extracted_*') ]] \
        || fail "the extracted folder survived SIGTERM"
    ok "SIGTERM: the runtime passed it on and removed the extracted folder"
fi

# ---------------------------------------------------------------------------------------------
step "runtime contract (a tiny image on the same runtime)"
if command -v mksquashfs >/dev/null; then
    head -c "$offset" "$image" >runtime
    mkdir -p "mini/sub dir"
    cat >mini/AppRun <<'EOF'
#!/bin/sh
printf 'APPIMAGE=%s\nAPPDIR=%s\nARGV0=%s\nOWD=%s\n' "$APPIMAGE" "$APPDIR" "$ARGV0" "$OWD"
for a in "$@"; do printf 'arg=[%s]\n' "$a"; done
cat "$APPDIR/sub dir/data file"
exit 7
EOF
    chmod 0755 mini/AppRun
    echo payload >"mini/sub dir/data file"
    mksquashfs mini mini.squashfs -root-owned -noappend -quiet -no-progress >/dev/null
    cat runtime mini.squashfs >"mini app.AppImage"
    chmod 0755 "mini app.AppImage"
    mkdir -p "start here"
    check_contract() { # check_contract MODE OUTPUT RC
        local out=$2 rc=$3
        ((rc == 7)) || fail "$1: exit status $rc, AppRun exited 7"
        grep -qxF "APPIMAGE=$work/mini app.AppImage" <<<"$out" || fail "$1: APPIMAGE: $out"
        grep -qxF "ARGV0=../mini app.AppImage" <<<"$out" || fail "$1: ARGV0: $out"
        grep -qxF "OWD=$work/start here" <<<"$out" || fail "$1: OWD: $out"
        grep -q "^APPDIR=$work/tmp/" <<<"$out" || fail "$1: APPDIR: $out"
        local a
        for a in 'arg=[a b]' 'arg=[]' 'arg=[--x=*]'; do
            grep -qxF "$a" <<<"$out" || fail "$1: arguments: $out"
        done
        grep -qxF payload <<<"$out" || fail "$1: data file: $out"
    }
    rc=0
    out=$(cd "start here" && "${clean_env[@]}" APPIMAGE_EXTRACT_AND_RUN=1 \
        "../mini app.AppImage" 'a b' '' '--x=*') || rc=$?
    check_contract extract-and-run "$out" "$rc"
    ok "extract-and-run: APPIMAGE, APPDIR, ARGV0, OWD, arguments with spaces, exit status 7"
    rc=0
    out=$(cd "start here" && "${clean_env[@]}" NO_CLEANUP=1 "../mini app.AppImage" \
        --appimage-extract-and-run 'a b' '' '--x=*' 2>/dev/null) || rc=$?
    check_contract --appimage-extract-and-run "$out" "$rc"
    kept=$(find "$work/tmp" -mindepth 1 -maxdepth 1 -name 'appimage_extracted_*' | wc -l)
    ((kept == 1)) || fail "NO_CLEANUP=1 kept $kept folders"
    rm -rf "$work"/tmp/appimage_extracted_*
    ok "--appimage-extract-and-run and NO_CLEANUP=1"
else
    note "mksquashfs missing: skipped"
fi

# ---------------------------------------------------------------------------------------------
step "FUSE (mounted mode)"
mount_pid=''
if [[ ! -e /dev/fuse ]]; then
    note "/dev/fuse does not exist here: skipped"
else
    "${clean_env[@]}" "$app" --appimage-mount >mount.out 2>mount.err &
    mount_pid=$!
    pids+=("$mount_pid")
    for _ in $(seq 50); do
        [[ -s mount.out ]] && break
        kill -0 "$mount_pid" 2>/dev/null || break
        sleep 0.1
    done
    if [[ ! -s mount.out ]]; then
        note "this machine cannot mount FUSE file systems ($(head -c 300 mount.err)): skipped"
        mount_pid=''
    fi
fi
if [[ -n $mount_pid ]]; then
    mnt=$(head -n 1 mount.out)
    [[ $mnt == "$work/tmp/.mount_"* ]] || fail "--appimage-mount printed '$mnt'"
    grep -qF " ${mnt// /\\040} fuse" /proc/mounts || fail "$mnt is not a FUSE mount"
    cmp -s "$mnt/usr/lib/libQt6Core.so.6" "$root/usr/lib/libQt6Core.so.6" \
        || fail "the mounted libQt6Core.so.6 differs from the extracted one"
    out=$("${clean_env[@]}" "$mnt/AppRun" --version)
    [[ $out =~ ^hexamill ]] || fail "$mnt/AppRun --version printed '$out'"
    ok "--appimage-mount: mounted at $mnt; files read back; AppRun --version: $out"
    kill -TERM "$mount_pid"
    wait "$mount_pid" || fail "--appimage-mount exited $? on SIGTERM"
    [[ ! -e $mnt ]] || fail "the mount point $mnt survived"
    ok "SIGTERM unmounted it and removed the mount point"

    rc=0
    out=$("${clean_env[@]}" "$app" ik 0 0 500 0 0 0 2>fuse.err) || rc=$?
    ((rc == 0)) || fail "mounted ik exited $rc: $(cat fuse.err)"
    grep -q 'cannot mount' fuse.err && fail "the mounted run fell back to extracting: $(cat fuse.err)"
    [[ $(grep -o '500\.169878' <<<"$out" | wc -l) == 6 ]] || fail "mounted ik printed '$out'"
    for _ in $(seq 50); do
        [[ -z $(find "$work/tmp" -mindepth 1 -maxdepth 1 -name '.mount_*') ]] && break
        sleep 0.1
    done
    [[ -z $(find "$work/tmp" -mindepth 1 -maxdepth 1 -name '.mount_*') ]] \
        || fail "the mount point survived the application"
    ok "mounted run: ik printed six 500.169878, unmounted afterwards"

    if [[ -f "mini app.AppImage" ]]; then
        rc=0
        out=$(cd "start here" && "${clean_env[@]}" "../mini app.AppImage" 'a b' '' '--x=*') \
            || rc=$?
        check_contract mounted "$out" "$rc"
        grep -q "^APPDIR=$work/tmp/.mount_mini" <<<"$out" || fail "mounted: APPDIR: $out"
        ok "mounted: APPIMAGE, APPDIR (.mount_mini...), ARGV0, OWD, arguments, exit status 7"
    fi
fi

printf '\ntest-appimage: all checks passed (%s, %s bytes)\n' "$name" "$(stat -c %s "$image")"
