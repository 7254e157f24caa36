#!/bin/bash
#------------------------------------------------------------------------------
# solverScenes.sh: the scenes of the matrix of extremes where the coupling
# matters (solverScenes.md), as short runs of demErosionFoam from the case
# templates in cases/<scene>/. Prints one CSV row per check on stdout, no
# header:
#     scene,parameter,expected,measured,deviation,verdict,note
# verdict: ok (within the stated tolerance of the reference), clear stop (the
# run stopped before it wrote a wrong number, with a message that names the
# particle or the keyword and what to change: the words are checked in the
# log), FAIL (anything else). The runs go to build/validation/extremes/
# solverScenes (or $SOLVERSCENES_WORK); the solver comes from etc/bashrc.
# About two minutes on one core.
#   ./solverScenes.sh            all scenes
#   ./solverScenes.sh SCENE...   some of them (particleLargerThanCell
#       manyParticlesInCell fluidisedBed dragDilute cfdStep nanGasVelocity
#       injectionOverlap)
#------------------------------------------------------------------------------
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
command -v demErosionFoam > /dev/null 2>&1 || . "$root/etc/bashrc" > /dev/null 2>&1
command -v demErosionFoam > /dev/null 2>&1 || {
    echo "solverScenes.sh: no demErosionFoam (run ./Allwmake, source etc/bashrc)" >&2
    exit 1
}
export PYTHONDONTWRITEBYTECODE=1
lib="$root/tests/cases/lib"
work=${SOLVERSCENES_WORK:-$root/build/validation/extremes/solverScenes}
mkdir -p "$work"

py() { python3 "$here/solverScenes.py" "$lib" "$@"; }

# row FIELDS...: one CSV row (commas inside a field become ';')
row()
{
    local f=() x
    for x in "$@"; do f+=("${x//,/;}"); done
    (IFS=,; echo "${f[*]}")
}

# newCase SCENE NAME: a fresh copy of cases/SCENE as $work/SCENE/NAME (printed)
newCase()
{
    local dir="$work/$1/$2"
    rm -rf "$dir" && mkdir -p "$work/$1" && cp -r "$here/cases/$1" "$dir" && echo "$dir"
}

# set CASE FILE KEY VALUE: one dictionary entry
set_()
{
    foamDictionary "$1/$2" -entry "$3" -set "$4" > /dev/null 2>&1 \
        || echo "solverScenes.sh: could not set $3 in $1/$2" >&2
}

# prepare CASE: mesh and 0 from 0.orig; run CASE [VAR=VALUE...]: the solver
prepare()
{
    (cd "$1" && blockMesh > log.blockMesh 2>&1 && rm -rf 0 && cp -r 0.orig 0)
}
run()
{
    local c="$1"; shift
    (cd "$c" && env "$@" demErosionFoam > log 2>&1)
}

# written CASE: the times written after 0
written()
{
    local t out=""
    for t in $(ls "$1"); do
        case "$t" in 0|0.orig) continue ;; esac
        [[ "$t" =~ ^[0-9.e+-]+$ ]] && out="$out $t"
    done
    echo $out
}

# stopRow SCENE PARAMETER CASE STATUS LASTGOOD NOTE WORD...: clear stop when the
# run stopped (non-zero status), wrote no time after LASTGOOD (0: none at all;
# auto: none from the time the message says nothing was written for) and its
# log holds every WORD; FAIL otherwise
stopRow()
{
    local scene="$1" param="$2" c="$3" rc="$4" last="$5" note="$6"; shift 6
    local log="$c/log" missing="" w t late=""
    if [ "$last" = auto ]; then
        # the times before the one the message says nothing was written for
        last=$(grep -o "Nothing was written for time [0-9.e+-]*" "$log" | awk '{print $NF}' | head -n 1)
        last=$(python3 -c "print(float('${last:-0}') - 1e-9)")
    fi
    for w in "$@"; do grep -qF -- "$w" "$log" || missing="$missing '$w'"; done
    for t in $(written "$c"); do
        python3 -c "import sys; sys.exit(0 if float('$t') <= float('$last') + 1e-12 else 1)" || late="$late $t"
    done
    local msg
    msg=$(grep -m1 -A1 -E "FOAM FATAL|demErosionFoam: floating" "$log" | tail -n 1 \
        | cut -c1-220 | tr -d ',"')
    if [ "$rc" -ne 0 ] && [ -z "$missing" ] && [ -z "$late" ]; then
        row "$scene" "$param" stop stop - "clear stop" "$note; message: $msg"
    else
        row "$scene" "$param" stop "$([ "$rc" -ne 0 ] && echo stop || echo ran)" - FAIL \
            "$note; status $rc; missing words:${missing:- none}; written after the last good time:${late:- none}; message: $msg"
    fi
}

# cellVolumes CASE TIME: the field V (cell volumes) at TIME
cellVolumes()
{
    (cd "$1" && postProcess -func writeCellVolumes -time "$2" > log.writeCellVolumes 2>&1)
}

#------------------------------------------------------------------------------
# 1. A particle larger than its cell (d/dx = 2)
scene_particleLargerThanCell()
{
    local s=particleLargerThanCell c rc
    local words=("Particle 0" "too large for its cell" "d/dx = 2" "Coarsen the mesh" "coupling/mode oneWay")

    c=$(newCase $s twoWay); prepare "$c"; run "$c"; rc=$?
    stopRow $s "d/dx=2 twoWay" "$c" $rc 0 \
        "1 mm bead in 0.5 mm cells; two-way coupled (its volume 4.2 times its cell's)" "${words[@]}"

    c=$(newCase $s twoWaySmoothed)
    set_ "$c" constant/demProperties coupling/smoothingLength 1e-3
    set_ "$c" system/fvSolution solvers/demSolidFractionSmooth \
        "{ solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }"
    prepare "$c"; run "$c"; rc=$?
    stopRow $s "d/dx=2 twoWay smoothingLength=d" "$c" $rc 0 \
        "as above with the void fraction smoothed over 1 mm (it spreads the volume; not the drag's reaction)" \
        "${words[@]}"

    c=$(newCase $s oneWay)
    set_ "$c" constant/demProperties coupling/mode oneWay
    prepare "$c"; run "$c"
    py settle $s "d/dx=2 oneWay v_t" "$c" SchillerNaumann 0.01 1 \
        "one-way (no void fraction; the gas at rest): the drag law alone; 120 ms = 8.6 response times"

    c=$(newCase $s twoWayAtOne)
    sed -i 's/(20 20 32)/(10 10 16)/' "$c/system/blockMeshDict"
    set_ "$c" system/controlDict endTime 0.002
    set_ "$c" system/controlDict writeInterval 0.002
    prepare "$c"; run "$c"; cellVolumes "$c" 0.002
    local warned="no d/dx warning"
    grep -q "d/dx = 1 > 0.5" "$c/log" && warned="the log warns d/dx = 1 > 0.5"
    py solidVolume $s "d/dx=1 twoWay solid volume" "$c" 0.002 0.3 \
        "1 mm bead in 1 mm cells (below the limit 1.10): its volume 0.52 of its cell; $warned"
}

#------------------------------------------------------------------------------
# 2. A cell holding many particles
lattice729()
{
    python3 - "$1" <<'EOF'
import sys
n, s, o = 9, 1.1e-3, 0.01 + 0.55e-3
with open(sys.argv[1], "w") as f:
    f.write("// ((x y z) d): 9 x 9 x 9 beads of 1 mm, spacing 1.1 mm, all in the centre cell\n")
    f.write("%d\n(\n" % n**3)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                f.write("((%.9g %.9g %.9g) 1e-3)\n" % (o + i*s, o + j*s, o + k*s))
    f.write(")\n")
EOF
}

scene_manyParticlesInCell()
{
    local s=manyParticlesInCell c
    for fluid in liquid air airCell; do
        c=$(newCase $s $fluid)
        [ $fluid = airCell ] && set_ "$c" constant/demProperties coupling/interpolation cell
        lattice729 "$c/constant/particlePositions"
        set_ "$c" system/controlDict endTime 0.05
        set_ "$c" system/controlDict writeInterval 0.001
        if [ $fluid != liquid ]; then
            set_ "$c" constant/transportProperties rho 1.2
            set_ "$c" constant/transportProperties nu 1.5e-5
        fi
        prepare "$c"; run "$c"; cellVolumes "$c" 0.001
        if [ $fluid = liquid ]; then
            py alphaCell $s "729 in one cell alpha" "$c" 0.001 13 729 1e-3 \
                "four-way Gidaspow; 729 beads of 1 mm in the centre 10 mm cell; at the end of the first CFD step"
        fi
        [ $fluid != airCell ] && py stable $s "729 in one cell $fluid stable" "$c" 729 0.03 \
            "$fluid; the cloud falls 20 mm and piles on the floor in 50 ms"
        [ $fluid = air ] && py gasNotFaster $s "729 in one cell air gas speed" "$c" \
            "air (mass loading 800 in the cell); cellPoint interpolation (the default)"
        [ $fluid = airCell ] && py gasNotFaster $s "729 in one cell air gas speed interpolation cell" "$c" \
            "as above with coupling/interpolation cell"
    done
}

#------------------------------------------------------------------------------
# 3. A bed near close packing under fluidisation
scene_fluidisedBed()
{
    local s=fluidisedBed c umf eps H W k Us
    read -r umf eps H W < <(py bedUmf "$here/cases/$s" 1.2 1.8e-5)
    for k in 0.5 1.5 2; do
        Us=$(python3 -c "print('%.6g' % ($k*$umf))")
        c=$(newCase $s air_$k)
        set_ "$c" constant/transportProperties rho 1.2
        set_ "$c" constant/transportProperties nu 1.5e-5
        sed -i "s/value           uniform (0 0 0);/value           uniform (0 0 $Us);/" "$c/0.orig/U"
        set_ "$c" system/controlDict endTime "$([ $k = 0.5 ] && echo 0.2 || echo 0.4)"
        set_ "$c" system/controlDict writeInterval 0.01
        prepare "$c"; run "$c"
        if [ $k = 0.5 ]; then
            py bedDp $s "air U=0.5 U_mf" "$c" 1.2 1.8e-5 "$Us" fixed 0.10 0.1 \
                "2000 glass beads of 1 mm (solid fraction $(python3 -c "print('%.3f' % (1 - $eps))")) in air; U_mf $(python3 -c "print('%.3g' % $umf)") m/s from Ergun; superficial U $Us m/s; tolerance: Ergun's accuracy"
        else
            py bedDp $s "air U=$k U_mf" "$c" 1.2 1.8e-5 "$Us" fluidised 0.03 0.1 \
                "as above at superficial U $Us m/s; frictionless walls: the gas carries the whole bed"
        fi
    done
    c=$(newCase $s liquid_2)
    Us=$(py bedUmf "$here/cases/$s" 1000 0.01 | awk '{printf "%.6g", 2*$1}')
    sed -i "s/value           uniform (0 0 0);/value           uniform (0 0 $Us);/" "$c/0.orig/U"
    # the binned void fraction jumps when a centre crosses a face: in a liquid
    # the displaced flow through the packed cells makes a pressure spike of
    # some kPa; smoothingLength = dx spreads it (solverScenes.md)
    set_ "$c" constant/demProperties coupling/smoothingLength 4e-3
    set_ "$c" system/controlDict endTime 0.2
    set_ "$c" system/controlDict writeInterval 0.005
    prepare "$c"; run "$c"
    py bedDp $s "liquid U=2 U_mf smoothingLength dx" "$c" 1000 0.01 "$Us" fluidised 0.03 0.05 \
        "the same bed in a liquid (1000 kg/m3; 0.01 Pa s; density ratio 2.5) at superficial U $Us m/s; coupling/smoothingLength 4 mm (the cell)"
}

#------------------------------------------------------------------------------
# 4. One particle in an empty domain: each drag law's isolated-sphere limit
scene_dragDilute()
{
    local s=dragDilute c law mode
    for law in SchillerNaumann DiFelice Gidaspow Beetstra; do
        for mode in oneWay twoWay; do
            c=$(newCase $s ${law}_$mode)
            set_ "$c" constant/demProperties coupling/drag $law
            set_ "$c" constant/demProperties coupling/mode $mode
            prepare "$c"; run "$c"
            if [ $mode = oneWay ]; then
                py settle $s "$law oneWay v_t" "$c" $law 0.01 1 \
                    "1 mm glass bead in a liquid at rest (one-way: alpha_f = 1)"
            else
                py settle $s "$law twoWay v_t" "$c" $law 0.10 3 \
                    "two-way (alpha_f = 0.992 in its 4 mm cell; the gas of its cell follows it a little: tests/cases/terminalVelocity)"
            fi
        done
    done
}

#------------------------------------------------------------------------------
# 5. The CFD step at 0.5, 1 and 2 x its limit; the DEM step set by hand
hydrostaticP()
{
    # hydrostaticP CASE: 0/p = g.x of the cell centres of the 5 x 5 x 20 box of
    # 4 mm cells, so that the particles feel their buoyancy from the first
    # CFD step on (model A takes grad(p) of the step before)
    python3 - "$1/0/p" <<'EOF2'
import sys
p = sys.argv[1]
s = open(p).read()
vals = ["%.9g" % (-9.81*(k + 0.5)*4e-3) for k in range(20) for j in range(5) for i in range(5)]
s = s.replace("internalField   uniform 0;",
              "internalField   nonuniform List<scalar> %d\n(\n%s\n)\n;" % (len(vals), "\n".join(vals)))
open(p, "w").write(s)
EOF2
}

scene_cfdStep()
{
    local s=cfdStep c rc k dt vt limit
    vt=$(python3 -c "
import sys; sys.path.insert(0, '$here'); sys.argv = ['', '$lib']
import solverScenes as ss; print('%.9g' % ss.terminalVelocity('SchillerNaumann', 1e-3, 2500, 1000, 0.01))")
    limit=$(python3 -c "print('%.6g' % (4e-3/$vt))")   # dx/v_t: one cell per CFD step
    local words=("Particle 0" "cells per CFD step" "Set deltaT in system/controlDict" "adjustTimeStep yes")
    for k in 0.5 1 2; do
        dt=$(python3 -c "print('%.6g' % ($k*$limit))")
        c=$(newCase $s fixed_$k)
        set_ "$c" system/controlDict deltaT "$dt"
        set_ "$c" system/controlDict endTime "$(python3 -c "print('%.6g' % (12*$limit))")"
        set_ "$c" system/controlDict writeControl timeStep
        set_ "$c" system/controlDict writeInterval 1
        prepare "$c"; hydrostaticP "$c"; run "$c"; rc=$?
        if [ $rc -eq 0 ]; then
            py settle $s "deltaT=$k x dx/v_t" "$c" SchillerNaumann 0.05 3 \
                "two-way settling from a hydrostatic p; particle Courant number |v| deltaT/dx about $k (limit 1); tolerance: two-way's 3 % plus 2 %"
        else
            stopRow $s "deltaT=$k x dx/v_t" "$c" $rc auto \
                "two-way settling from a hydrostatic p at particle Courant number |v| deltaT/dx about $k (limit 1)" \
                "${words[@]}"
        fi
    done

    for k in 0.5 2; do
        c=$(newCase $s adjustable_$k)
        set_ "$c" system/controlDict deltaT "$(python3 -c "print('%.6g' % ($k*$limit))")"
        set_ "$c" system/controlDict endTime "$(python3 -c "print('%.6g' % (12*$limit))")"
        set_ "$c" system/controlDict adjustTimeStep yes
        set_ "$c" system/controlDict maxCo 1
        set_ "$c" system/controlDict maxDeltaT 1
        set_ "$c" system/controlDict writeControl timeStep
        set_ "$c" system/controlDict writeInterval 1
        prepare "$c"; hydrostaticP "$c"; run "$c"; rc=$?
        if [ $rc -eq 0 ]; then
            local coMax
            coMax=$(grep -o "particle Courant number [0-9.e+-]*" "$c/log" | awk '{if ($4 > m) m = $4} END {printf "%.3g", m}')
            py settle $s "adjustTimeStep maxCo=1 from $k x dx/v_t" "$c" SchillerNaumann 0.05 3 \
                "as above with adjustTimeStep yes and maxCo 1 from deltaT = $k dx/v_t: maxCo also keeps the particle Courant number near 1 (largest $coMax)"
        else
            stopRow $s "adjustTimeStep maxCo=1 from $k x dx/v_t" "$c" $rc 0 \
                "adjustTimeStep yes and maxCo 1 from deltaT = $k dx/v_t (setDeltaT lengthens the first step 1.2 times): beyond 2 at the first step" \
                "${words[@]}"
        fi
    done

    # The DEM step by hand; the engine's limit as its own message states it
    # (a first run with a step far too large)
    local dtDem
    c=$(newCase dragDilute demStep_probe)
    set_ "$c" constant/demProperties timeStep/deltaT 1e-3
    prepare "$c"; run "$c"
    dtDem=$(grep -o "exceeds the stable limit [0-9.e+-]*" "$c/log" | head -n 1 | awk '{print $NF}')
    for k in 0.5 2; do
        c=$(newCase dragDilute demStep_$k)
        set_ "$c" constant/demProperties timeStep/deltaT "$(python3 -c "print('%.6g' % ($k*$dtDem))")"
        prepare "$c"; run "$c"; rc=$?
        if [ $k = 0.5 ]; then
            py settle $s "DEM deltaT=0.5 x limit" "$c" SchillerNaumann 0.01 1 \
                "one-way settling with timeStep/deltaT = 0.5 x the engine's limit ($dtDem s: the Hertz contact time at 1 m/s over 20)"
        else
            stopRow $s "DEM deltaT=2 x limit" "$c" $rc 0 \
                "timeStep/deltaT = 2 x the engine's limit ($dtDem s)" \
                "timeStep/deltaT" "exceeds the stable limit" "Set timeStep/deltaT to at most"
        fi
    done
}

#------------------------------------------------------------------------------
# 6. A NaN in the gas velocity
nanU()
{
    # nanU CASE FORMAT VALUE: 0/U with VALUE as the y component of cell 87
    python3 - "$1/0/U" "$2" "$3" <<'EOF'
import struct, sys
path, fmt, value = sys.argv[1], sys.argv[2], sys.argv[3]
n = 250
text = open(path).read()
head, tail = text.split("internalField")[0], text.split("internalField")[1].split(";", 1)[1]
if fmt == "ascii":
    body = "internalField   nonuniform List<vector> %d\n(\n" % n + "".join(
        "(0 %s 0)\n" % value if i == 87 else "(0 0 0)\n" for i in range(n)) + ")\n;"
    open(path, "w").write(head + body + tail)
else:
    head = head.replace("format      ascii;", "format      binary;\n    arch        \"LSB;label=32;scalar=64\";")
    vals = [0.0]*(3*n)
    vals[3*87 + 1] = float(value)
    data = struct.pack("<%dd" % (3*n), *vals)
    with open(path, "wb") as f:
        f.write((head + "internalField   nonuniform List<vector> %d\n(" % n).encode())
        f.write(data)
        f.write((")\n;" + tail).encode())
EOF
}

inletTable()
{
    # inletTable CASE VALUE: the inlet velocity from a table, VALUE from 3 ms on
    python3 - "$1" "$2" <<'EOF'
import sys
case, value = sys.argv[1], sys.argv[2]
p = case + "/0/U"
s = open(p).read()
s = s.replace("""        type            fixedValue;
        value           uniform (0 0 0.001);""", """        type            uniformFixedValue;
        uniformValue
        {
            type            csvFile;
            nHeaderLine     0;
            refColumn       0;
            componentColumns (1 2 3);
            separator       ",";
            mergeSeparators no;
            file            "constant/inletVelocity.csv";
            outOfBounds     clamp;
            interpolationScheme linear;
        }""")
open(p, "w").write(s)
open(case + "/constant/inletVelocity.csv", "w").write(
    "0,0,0,0.001\n0.002,0,0,0.001\n0.003,0,0,%s\n1,0,0,%s\n" % (value, value))
EOF
}

scene_nanGasVelocity()
{
    local s=nanGasVelocity c rc
    c=$(newCase $s asciiNan); prepare "$c"; nanU "$c" ascii nan; run "$c"; rc=$?
    stopRow $s "0/U nan (ascii)" "$c" $rc 0 "'(0 nan 0)' for cell 87 in 0/U" \
        "gas field U" "at line" "cell 87" "Correct that value"

    c=$(newCase $s binaryNan); prepare "$c"; nanU "$c" binary nan; run "$c"; rc=$?
    stopRow $s "0/U NaN (binary)" "$c" $rc 0 "a NaN for cell 87 in a binary 0/U" \
        "gas field U" "cell 87" "(0 nan 0)" "Correct"

    c=$(newCase $s ascii1e400); prepare "$c"; nanU "$c" ascii 1e400; run "$c"; rc=$?
    stopRow $s "0/U 1e400 (ascii)" "$c" $rc 0 "1e400 (beyond a double) for cell 87 in 0/U; FOAM_SIGFPE trap" \
        "floating-point exception" "while reading the fields" "Reading field U" "correct it"

    c=$(newCase $s inletNan); prepare "$c"; inletTable "$c" nan; run "$c" FOAM_SIGFPE=false; rc=$?
    stopRow $s "inlet U NaN at t=3 ms (no FPE trap)" "$c" $rc 0.002 \
        "the inlet's table gives NaN from 3 ms on; FOAM_SIGFPE=false: the NaN reaches the fields" \
        "gas field U" "patch 'inlet'" "uniformFixedValue" "correct it"

    c=$(newCase $s inlet1e200); prepare "$c"; inletTable "$c" 1e200; run "$c"; rc=$?
    stopRow $s "inlet U 1e200 at t=3 ms (FPE trap)" "$c" $rc 0.002 \
        "the inlet's table gives 1e200 m/s from 3 ms on: U U overflows in the momentum equation" \
        "floating-point exception" "patch 'inlet'" "correct it"

    c=$(newCase $s inletNanTrap); prepare "$c"; inletTable "$c" nan; run "$c"; rc=$?
    stopRow $s "inlet U NaN in its table (FPE trap)" "$c" $rc 0 \
        "the same table with the trap on: reading the table traps" \
        "floating-point exception" "while reading the fields" "Reading field U" "correct it"
}

#------------------------------------------------------------------------------
# 7. A particle injected overlapping a wall or another particle
positions()
{
    # positions CASE "x y z d" ...: the positions file (mm)
    local f="$1/constant/particlePositions" p; shift
    { echo "$#"; echo "("; for p in "$@"; do
        echo "$p" | awk '{printf "((%.9g %.9g %.9g) %.9g)\n", $1*1e-3, $2*1e-3, $3*1e-3, $4*1e-3}'
      done; echo ")"; } > "$f"
}

scene_injectionOverlap()
{
    local s=injectionOverlap c rc
    c=$(newCase $s wall); positions "$c" "0.3 5 10 1"; prepare "$c"; run "$c"; rc=$?
    stopRow $s "positions: centre 0.3 d from a wall" "$c" $rc 0 "a 1 mm bead 0.3 mm from the side wall (overlap 40 % of R)" \
        "Particle 0" "touches the wall patch 'walls'" "Move it clear"

    local ov x2
    for ov in 20 5; do
        x2=$(python3 -c "print(5 + 1 - $ov/100*0.5)")
        c=$(newCase $s pair_$ov); positions "$c" "5 5 10 1" "$x2 5 10 1"; prepare "$c"; run "$c"; rc=$?
        stopRow $s "positions: two beads overlapping $ov % of R" "$c" $rc 0 \
            "E = 5 GPa; before: $( [ $ov = 20 ] && echo 'the first step stopped blaming a soft contact or a large step' || echo 'both left at 3.1 m/s')" \
            "Particle 1" "overlaps" "$ov % of the smaller radius" "Move it clear"
    done

    c=$(newCase $s pair_0.05); x2=$(python3 -c "print(5 + 1 - 0.0005*0.5)")
    positions "$c" "5 5 10 1" "$x2 5 10 1"
    set_ "$c" system/controlDict endTime 0.001
    set_ "$c" system/controlDict writeInterval 0.001
    prepare "$c"; run "$c"
    py release $s "positions: two beads overlapping 0.05 % of R" "$c" 0.001 5e9 0.25 0.0005 \
        "below the 0.1 % accepted (resting contacts of a packing)"

    # Patch injection through an inlet half covered by a layer of beads
    c=$(newCase $s patch)
    local layer=() i j
    for i in 0 1 2 3 4; do for j in 0 1 2 3 4 5 6 7 8; do
        layer+=("$(python3 -c "print($i + 0.501, $j + 0.501, 0.5001, 1)")")
    done; done
    positions "$c" "${layer[@]}"
    python3 - "$c/constant/demProperties" <<'EOF'
import sys
p = sys.argv[1]
s = open(p).read()
s = s.replace("""injection
{""", """injection
{
    feed
    {
        type            patch;
        patch           inlet;
        material        glass;
        massFlowRate    2.6e-3;     // 2000 beads a second
        duration        0.01;
        sizeDistribution { type fixed; d 1e-3; }
        velocity        (0 0 0.05);
    }""")
open(p, "w").write(s)
EOF
    set_ "$c" system/controlDict endTime 0.02
    set_ "$c" system/controlDict writeInterval 0.005
    prepare "$c"; run "$c"
    py patchInjection $s "patch injection into an occupied inlet" "$c" 45 \
        "a layer of 45 beads resting on half of the inlet; E = 5 GPa"
}

#------------------------------------------------------------------------------
scenes=${*:-particleLargerThanCell manyParticlesInCell fluidisedBed dragDilute cfdStep nanGasVelocity injectionOverlap}
for scene in $scenes; do
    "scene_$scene"
done
exit 0
