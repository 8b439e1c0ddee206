#!/usr/bin/env bash
# CTest packaging.deb: builds the DEB with CPack (cpack -G DEB) and checks its file list
# (dpkg-deb -c), its control fields (dpkg-deb -I / -f) and a few properties of the files.
# Usage: test-deb.sh CPACK BUILD_DIR SOURCE_DIR VERSION
set -euo pipefail
cpack=${1:?usage: test-deb.sh CPACK BUILD_DIR SOURCE_DIR VERSION}
build=${2:?} source=${3:?} version=${4:?}

ok() { printf '   ok: %s\n' "$*"; }
fail() { printf '   FAIL: %s\n' "$*" >&2; exit 1; }

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$cpack" --config "$build/CPackConfig.cmake" -G DEB -B "$out" >"$out/cpack.log" 2>&1 \
    || { cat "$out/cpack.log" >&2; fail "cpack -G DEB failed"; }
debs=("$out"/*.deb)
[[ ${#debs[@]} == 1 && -f ${debs[0]} ]] || fail "cpack made no single package: ${debs[*]}"
deb=${debs[0]}
arch=$(dpkg --print-architecture)
[[ ${deb##*/} == "hexamill_${version}_${arch}.deb" ]] || fail "package file name ${deb##*/}"
ok "cpack -G DEB: ${deb##*/} ($(stat -c %s "$deb") bytes)"

# ---- files
files=$(dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|')
expected=(
    /usr/bin/hexamill
    /usr/share/applications/hexamill.desktop
    /usr/share/metainfo/io.github.hexamill.HexaMill.metainfo.xml
    /usr/share/mime/packages/hexamill-gcode.xml
    /usr/share/icons/hicolor/scalable/apps/hexamill.svg
    /usr/share/man/man1/hexamill.1.gz
    /usr/share/doc/hexamill/copyright
    /usr/share/hexamill/machines/paper.json
)
for size in 16 24 32 48 64 128 256; do
    expected+=("/usr/share/icons/hicolor/${size}x${size}/apps/hexamill.png")
done
for f in "$source"/resources/examples/* "$source"/resources/machines/*; do
    [[ -f $f ]] && expected+=("/usr/share/hexamill/${f#"$source"/resources/}")
done
for f in "${expected[@]}"; do
    grep -qxF "$f" <<<"$files" || fail "dpkg-deb -c: $f is missing"
done
outside=$(grep -v -E '^/usr(/|$)|^/$' <<<"$files" || true)
[[ -z $outside ]] || fail "files outside /usr: $outside"
ok "dpkg-deb -c lists all ${#expected[@]} expected files, nothing outside /usr"

# ---- control fields
field() { dpkg-deb -f "$deb" "$1"; }
[[ $(field Package) == hexamill ]] || fail "Package: $(field Package)"
[[ $(field Version) == "$version" ]] || fail "Version: $(field Version)"
[[ $(field Architecture) == "$arch" ]] || fail "Architecture: $(field Architecture)"
[[ $(field Section) == science ]] || fail "Section: $(field Section)"
[[ $(field Priority) == optional ]] || fail "Priority: $(field Priority)"
[[ $(field Maintainer) =~ ^.+\ \<.+@.+\>$ ]] || fail "Maintainer: $(field Maintainer)"
[[ $(field Homepage) == https://* ]] || fail "Homepage: $(field Homepage)"
[[ -n $(field Installed-Size) ]] || fail "no Installed-Size"
depends=$(field Depends)
dep_names=$(sed -e 's/ *([^)]*)//g' -e 's/ *| */\n/g' -e 's/, */\n/g' <<<"$depends")
for dep in libc6 libstdc++6 libqt6core6 libqt6gui6 libqt6widgets6 libqt6svg6 libqt63drender6 libqt6keychain1; do
    grep -qxF "$dep" <<<"$dep_names" || fail "Depends lacks $dep: $depends"
done
description=$(field Description)
[[ $(head -n 1 <<<"$description") == *[A-Za-z]* && $(wc -l <<<"$description") -ge 2 ]] \
    || fail "Description needs a synopsis and a long description: $description"
ok "dpkg-deb -I: Package hexamill, Version $version, Section science, Architecture $arch"
ok "Depends: $depends"
recommends=$(field Recommends)
# Qt's own strings (standard buttons, file dialogs) come from Debian's package, not from ours.
grep -qE '(^|, )qt6-translations-l10n(,|$| )' <<<"$recommends" \
    || fail "Recommends lacks qt6-translations-l10n: $recommends"
ok "Recommends: $recommends"

# ---- the files themselves
root=$out/root
dpkg-deb -x "$deb" "$root"
rpath=$(readelf -d "$root/usr/bin/hexamill" | grep -E 'R(UN)?PATH' || true)
[[ -z $rpath ]] || fail "the installed binary has an RPATH/RUNPATH: $rpath"
readelf -S "$root/usr/bin/hexamill" | grep -q '\.symtab' && fail "the binary is not stripped"
gzip -t "$root/usr/share/man/man1/hexamill.1.gz" || fail "hexamill.1.gz is not valid gzip"
if command -v man >/dev/null; then
    man -l "$root/usr/share/man/man1/hexamill.1.gz" 2>&1 >/dev/null | grep . && fail "man warns"
fi
[[ $("$root/usr/bin/hexamill" --version) == "hexamill $version"* ]] || fail "hexamill --version"
# The packaged binary finds Debian's qtbase_de.qm (this machine has the recommended
# qt6-translations-l10n) and its own Indonesian catalogue of Qt's strings.
qm_de=/usr/share/qt6/translations/qtbase_de.qm
if [[ -f $qm_de ]]; then
    shown=$(env -i PATH=/usr/bin:/bin "HOME=$out" QT_QPA_PLATFORM=offscreen LANG=de_DE.UTF-8 \
        "$root/usr/bin/hexamill" --show-translations 2>/dev/null)
    grep -qxF "translation: $qm_de" <<<"$shown" || fail "German: $qm_de not loaded: $shown"
    grep -qxF 'standard buttons: Speichern | Verwerfen | Abbrechen' <<<"$shown" \
        || fail "German standard buttons: $shown"
    shown=$(env -i PATH=/usr/bin:/bin "HOME=$out" QT_QPA_PLATFORM=offscreen LANG=id_ID.UTF-8 \
        "$root/usr/bin/hexamill" --show-translations 2>/dev/null)
    grep -qxF 'standard buttons: Simpan | Buang | Batal' <<<"$shown" \
        || fail "Indonesian standard buttons: $shown"
    ok "hexamill --show-translations: German from $qm_de, Indonesian from its own catalogue"
else
    fail "$qm_de is missing: install qt6-translations-l10n (scripts/install-deps test)"
fi
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$root/usr/share/applications/hexamill.desktop" || fail "desktop file"
fi
perms=$(dpkg-deb -c "$deb" | awk '$1 !~ /^[dl]/ && $6 !~ /usr\/bin\// && $1 != "-rw-r--r--" {print $1, $6}')
[[ -z $perms ]] || fail "data files not 0644: $perms"
ok "binary stripped, no RPATH, runs; man page, desktop file and permissions fine"
echo "test-deb: all checks passed"
