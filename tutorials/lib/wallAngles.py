"""Angles on the tutorials' walls, shared by their post-processing scripts (python3
and pvpython alike: plain math, no numpy).

Elbow (tutorials/pneumaticElbow/makeBlockMeshDict): the flow enters along +x, the
bend's centre of curvature is at (0, 0, Rb), the bend turns the flow to +z.
    bendAngle(x, z, Rb)        angle along the bend [deg]: 0 at its entry, 90 at its
                               exit (below 0 in the inlet pipe, above 90 past it)
    aroundAngle(x, y, z, Rb)   angle around the pipe [deg] from the extrados (the
                               outer wall, farthest from the centre of curvature):
                               0 extrados, +-180 intrados, +90 the +y side
    onExtrados(x, z, Rb)       on the outer half of the bend's wall (farther from the
                               centre of curvature than the pipe's centre line)
Tube (tutorials/bubblingBedTube/makeBlockMeshDict): axis along y at (xc, zc).
    tubeAngle(x, z, xc, zc)    angle around the tube [deg] from its bottom, in
                               [0, 360): 90 the +x side, 180 its top
"""
import math

ELBOW_BEND_RADIUS = 1.5*0.0508      # tutorials/pneumaticElbow: Rb = 1.5 D [m]
TUBE_AXIS = (0.06, 0.07)            # tutorials/bubblingBedTube: (xc, zc) [m]


def bendAngle(x, z, Rb=ELBOW_BEND_RADIUS):
    return math.degrees(math.atan2(x, Rb - z))


def aroundAngle(x, y, z, Rb=ELBOW_BEND_RADIUS):
    th = math.atan2(x, Rb - z)
    # the centre line's point at this bend angle, and the outward normal of the bend
    cx, cz = Rb*math.sin(th), Rb - Rb*math.cos(th)
    ex, ez = math.sin(th), -math.cos(th)
    return math.degrees(math.atan2(y, (x - cx)*ex + (z - cz)*ez))


def onExtrados(x, z, Rb=ELBOW_BEND_RADIUS):
    return math.hypot(x, Rb - z) > Rb


def tubeAngle(x, z, xc=TUBE_AXIS[0], zc=TUBE_AXIS[1]):
    return math.degrees(math.atan2(x - xc, -(z - zc))) % 360
