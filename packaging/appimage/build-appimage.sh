#!/usr/bin/env bash
# Builds HexaMill-<arch>.AppImage: an AppDir holding the hexamill binary, Qt and every library
# and plugin it needs (except what must come from the host, see PACKAGING.md), squashed with
# mksquashfs and appended to HexaMill's own type-2 runtime (runtime.c).
# Run by the CMake target `appimage` (packaging/CMakeLists.txt); usage: --help.
set -euo pipefail

usage() {
    cat <<'EOF'
Usage: build-appimage.sh --binary FILE --runtime FILE --source-dir DIR --icons-dir DIR
                         --qt-plugins-dir DIR --appdir DIR --output FILE [--version V]
                         [--qt-translations-dir DIR --languages "de id"]

  --binary          the built hexamill executable
  --runtime         the AppImage runtime (ELF with "AI\x02" at offset 8)
  --source-dir      the HexaMill source tree (resources/ and LICENSE are read from it)
  --icons-dir       hicolor icon tree with <N>x<N>/apps/hexamill.png (rendered by the build)
  --qt-plugins-dir  Qt's plugin folder (platforms/, imageformats/, ...)
  --appdir          where to assemble the AppDir (emptied first)
  --output          the AppImage to write
  --version         version recorded in the desktop entry (X-AppImage-Version)
  --qt-translations-dir  Qt's translations folder (qtbase_<lang>.qm)
  --languages       HexaMill's interface languages besides English: their qtbase_<lang>.qm
                    are bundled where Qt has one (Qt has none for Indonesian; HexaMill
                    embeds its own, see translations/hexamill_qt_id.ts)
EOF
}

binary='' runtime='' source_dir='' icons_dir='' plugins_dir='' appdir='' output='' version=''
translations_dir='' languages=''
while (($#)); do
    case $1 in
    --binary) binary=$2 ;;
    --runtime) runtime=$2 ;;
    --source-dir) source_dir=$2 ;;
    --icons-dir) icons_dir=$2 ;;
    --qt-plugins-dir) plugins_dir=$2 ;;
    --appdir) appdir=$2 ;;
    --output) output=$2 ;;
    --version) version=$2 ;;
    --qt-translations-dir) translations_dir=$2 ;;
    --languages) languages=$2 ;;
    -h | --help) usage; exit 0 ;;
    *) echo "build-appimage: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
    shift 2
done

log() { printf 'build-appimage: %s\n' "$*"; }
die() { printf 'build-appimage: error: %s\n' "$*" >&2; exit 1; }

for v in binary runtime source_dir icons_dir plugins_dir appdir output; do
    [[ -n ${!v} ]] || die "--${v//_/-} is required (see --help)"
done
[[ -x $binary ]] || die "no executable at $binary"
[[ -f $runtime ]] || die "no runtime at $runtime"
[[ -d $plugins_dir/platforms ]] || die "no Qt plugins in $plugins_dir"
[[ $(head -c 11 "$runtime" | tail -c 3 | od -An -tx1 | tr -d ' \n') == 414902 ]] \
    || die "$runtime lacks the AppImage type-2 magic (AI\\x02 at offset 8)"
for tool in mksquashfs patchelf ldd strip od; do
    command -v "$tool" >/dev/null || die "$tool is needed (Debian: squashfs-tools, patchelf, binutils)"
done

# Libraries that must come from the host (PACKAGING.md): glibc, the C++ runtime, the GL stack,
# the X11/Wayland cores and a few system services. Matched against sonames. Bundling stops at
# them: their own dependencies are the host's business too.
host_libs=(
    'ld-linux*.so*' 'libc.so.*' 'libm.so.*' 'libdl.so.*' 'libpthread.so.*' 'librt.so.*'
    'libresolv.so.*' 'libnss_*' 'libutil.so.*' 'libmvec.so.*' 'libanl.so.*' 'libthread_db.so.*'
    'libstdc++.so.*' 'libgcc_s.so.*'
    'libGL.so.*' 'libEGL.so.*' 'libGLX.so.*' 'libGLdispatch.so.*' 'libOpenGL.so.*'
    'libGLESv2.so.*' 'libglapi.so.*' 'libdrm.so.*' 'libgbm.so.*'
    'libxcb.so.*' 'libX11.so.*' 'libX11-xcb.so.*' 'libxcb-dri2.so.*' 'libxcb-dri3.so.*'
    'libwayland-client.so.*' 'libICE.so.*' 'libSM.so.*'
    'libfontconfig.so.*' 'libfreetype.so.*' 'libharfbuzz.so.*' 'libfribidi.so.*'
    'libasound.so.*' 'libjack.so.*' 'libpipewire-*.so.*'
    'libz.so.*' 'libexpat.so.*' 'libgpg-error.so.*' 'libusb-1.0.so.*' 'libuuid.so.*'
    'libcom_err.so.*' 'libgmp.so.*'
)
is_host_lib() {
    local p
    for p in "${host_libs[@]}"; do
        # shellcheck disable=SC2053 # glob match on purpose
        [[ $1 == $p ]] && return 0
    done
    return 1
}

# Qt plugins: <kind>:<file globs>. Platforms: X11, Wayland, and offscreen/minimal for tests and
# headless use. renderers/ is Qt 3D's (the usual deploy tools miss it: "Unable to find renderer
# plugin"). platformthemes: the portal theme only; the GTK 3 theme would drag GTK in.
plugin_sets=(
    'platforms:libqxcb.so libqwayland-egl.so libqwayland-generic.so libqoffscreen.so libqminimal.so'
    'xcbglintegrations:*.so'
    'platforminputcontexts:*.so'
    'imageformats:*.so'
    'iconengines:*.so'
    'platformthemes:libqxdgdesktopportal.so'
    'wayland-decoration-client:*.so'
    'wayland-graphics-integration-client:*.so'
    'wayland-shell-integration:*.so'
    'renderers:*.so'
)
required_plugins=(platforms/libqxcb.so platforms/libqoffscreen.so platforms/libqminimal.so
    iconengines/libqsvgicon.so imageformats/libqsvg.so
    renderers/libopenglrenderer.so renderers/librhirenderer.so)

log "assembling $appdir"
rm -rf "$appdir"
mkdir -p "$appdir"/usr/{bin,lib,plugins} "$appdir"/usr/share/{applications,metainfo,mime/packages} \
    "$appdir"/usr/share/{hexamill,doc/hexamill} "$appdir"/usr/share/icons/hicolor/scalable/apps

# ---- binary and plugins: copy, remember their original paths for the dependency walk
declare -A source_of=() # AppDir path -> host path
cp "$binary" "$appdir/usr/bin/hexamill"
source_of[$appdir/usr/bin/hexamill]=$binary

plugins_dir=$(cd "$plugins_dir" && pwd -P)
bundled_plugins=()
for set in "${plugin_sets[@]}"; do
    kind=${set%%:*}
    [[ -d $plugins_dir/$kind ]] || continue
    for pattern in ${set#*:}; do
        for f in "$plugins_dir/$kind"/$pattern; do
            [[ -f $f ]] || continue
            mkdir -p "$appdir/usr/plugins/$kind"
            dest=$appdir/usr/plugins/$kind/${f##*/}
            cp -L "$f" "$dest"
            source_of[$dest]=$f
            bundled_plugins+=("$kind/${f##*/}")
        done
    done
done
for p in "${required_plugins[@]}"; do
    [[ -f $appdir/usr/plugins/$p ]] || die "required Qt plugin $p not found in $plugins_dir"
done

# ---- libraries: the NEEDED closure of the binary and the plugins, minus the host's
# ldd resolves every soname each root loads (as the host's loader would); the walk itself follows
# DT_NEEDED so that it can stop at host libraries.
declare -A resolved=() # soname -> host path
for elf in "${!source_of[@]}"; do
    while read -r name arrow path _; do
        [[ $arrow == '=>' ]] || continue
        [[ $path == not ]] && die "${source_of[$elf]} needs $name, which is not installed"
        resolved[$name]=$path
    done < <(env -u LD_LIBRARY_PATH -u LD_PRELOAD ldd "${source_of[$elf]}")
done

declare -A bundled=() # soname -> 1
queue=("${!source_of[@]}")
while ((${#queue[@]})); do
    elf=${queue[0]}
    queue=("${queue[@]:1}")
    while read -r name; do
        [[ -n $name ]] || continue
        is_host_lib "$name" && continue
        [[ -n ${bundled[$name]:-} ]] && continue
        path=${resolved[$name]:-}
        [[ -n $path ]] || die "cannot resolve $name (needed by ${source_of[$elf]})"
        dest=$appdir/usr/lib/$name
        cp -L "$path" "$dest"
        chmod 0644 "$dest"
        bundled[$name]=1
        source_of[$dest]=$path
        queue+=("$dest")
    done < <(patchelf --print-needed "${source_of[$elf]}")
done
log "bundled ${#bundled[@]} libraries and ${#bundled_plugins[@]} plugins"

# ---- strip, then RUNPATH per folder (DT_RUNPATH is not transitive: every ELF gets its own)
while IFS= read -r -d '' f; do
    strip --strip-unneeded "$f"
    # shellcheck disable=SC2016 # $ORIGIN is for the dynamic loader, not for the shell
    case ${f#"$appdir"/usr/} in
    bin/*) rpath='$ORIGIN/../lib' ;;
    lib/*) rpath='$ORIGIN' ;;
    plugins/*/*) rpath='$ORIGIN/../../lib' ;;
    *) die "unexpected ELF file $f" ;;
    esac
    patchelf --set-rpath "$rpath" "$f"
done < <(find "$appdir/usr/bin" "$appdir/usr/lib" "$appdir/usr/plugins" -type f -print0)

# Qt's own translations (standard buttons, file dialogs), where QLibraryInfo finds them through
# qt.conf below; ui/application.cpp also looks there itself, should Qt's path be wrong.
mkdir -p "$appdir/usr/share/qt6/translations"
for lang in $languages; do
    qm=$translations_dir/qtbase_$lang.qm
    if [[ -n $translations_dir && -f $qm ]]; then
        cp "$qm" "$appdir/usr/share/qt6/translations/"
    else
        log "no qtbase_$lang.qm in '$translations_dir' (Qt has none for some languages, such as" \
            "Indonesian; for the others: Debian's qt6-translations-l10n)"
    fi
done

cat >"$appdir/usr/bin/qt.conf" <<'EOF'
[Paths]
Prefix = ../
Plugins = plugins
Translations = share/qt6/translations
EOF

# ---- desktop integration and data
res=$source_dir/resources
# AppRun: a symlink is enough. Qt finds qt.conf next to the real executable (it resolves
# /proc/self/exe), and the RUNPATHs find the libraries; no environment needs to change, so
# nothing leaks into processes the application starts.
ln -s usr/bin/hexamill "$appdir/AppRun"
cp "$res/hexamill.desktop" "$appdir/usr/share/applications/hexamill.desktop"
{
    cat "$res/hexamill.desktop"
    [[ -z $version ]] || printf 'X-AppImage-Version=%s\n' "$version"
} >"$appdir/hexamill.desktop"
cp "$res/io.github.hexamill.HexaMill.metainfo.xml" "$appdir/usr/share/metainfo/"
cp "$res/mime/hexamill-gcode.xml" "$appdir/usr/share/mime/packages/"
cp "$res/icons/hexamill.svg" "$appdir/usr/share/icons/hicolor/scalable/apps/hexamill.svg"
for png in "$icons_dir"/*/apps/hexamill.png; do
    size=${png#"$icons_dir"/}
    size=${size%%/*}
    mkdir -p "$appdir/usr/share/icons/hicolor/$size/apps"
    cp "$png" "$appdir/usr/share/icons/hicolor/$size/apps/hexamill.png"
done
[[ -f $icons_dir/256x256/apps/hexamill.png ]] || die "no 256x256 icon in $icons_dir"
cp "$icons_dir/256x256/apps/hexamill.png" "$appdir/hexamill.png"
cp "$icons_dir/256x256/apps/hexamill.png" "$appdir/.DirIcon"
for d in machines examples; do
    mkdir -p "$appdir/usr/share/hexamill/$d"
    if [[ -d $res/$d ]]; then
        cp -R "$res/$d/." "$appdir/usr/share/hexamill/$d/"
    fi
done
[[ -f $source_dir/LICENSE ]] && cp "$source_dir/LICENSE" "$appdir/usr/share/doc/hexamill/LICENSE"

# Licences of the bundled libraries (Qt is LGPL): the Debian copyright file of each package.
if command -v dpkg-query >/dev/null; then
    lib_paths=()
    for f in "${!source_of[@]}"; do
        [[ $f == "$appdir/usr/lib/"* ]] && lib_paths+=("$(readlink -f "${source_of[$f]}")")
    done
    while read -r pkg; do
        pkg=${pkg%%:*}
        src=/usr/share/doc/$pkg/copyright
        if [[ -f $src ]]; then
            mkdir -p "$appdir/usr/share/doc/$pkg"
            cp "$src" "$appdir/usr/share/doc/$pkg/copyright"
        fi
    done < <(dpkg -S "${lib_paths[@]}" 2>/dev/null | cut -d' ' -f1 | tr -d ',' | sort -u)
fi

# ---- check the bundle before squashing it: everything resolves, from the AppDir itself
missing=$(find "$appdir/usr" -type f \( -name '*.so*' -o -path '*/bin/hexamill' \) \
    -exec env -i ldd {} \; 2>/dev/null | grep 'not found' | sort -u || true)
[[ -z $missing ]] || die "unresolved libraries in the AppDir:"$'\n'"$missing"
env -i "$appdir/AppRun" --version >/dev/null || die "$appdir/AppRun --version failed"

# ---- squash and append to the runtime
comp=gzip
if { mksquashfs -help 2>&1 || true; } | grep -qE '^[[:space:]]+zstd'; then
    comp=zstd
fi
tmp=$output.tmp
squashfs=$output.squashfs
rm -f "$tmp" "$squashfs"
log "mksquashfs ($comp)"
mksquashfs "$appdir" "$squashfs" -root-owned -noappend -comp "$comp" -quiet -no-progress >/dev/null
cat "$runtime" "$squashfs" >"$tmp"
rm -f "$squashfs"
chmod 0755 "$tmp"
mv -f "$tmp" "$output"
log "wrote $output ($(($(stat -c %s "$output") / 1024 / 1024)) MiB; runtime $(stat -c %s "$runtime") bytes)"
