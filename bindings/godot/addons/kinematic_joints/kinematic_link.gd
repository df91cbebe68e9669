tool
extends Spatial
class_name KinematicLink, "res://addons/kinematic_joints/icons/link.svg"
# One rigid body of a KinematicMechanism. Its global transform when the mechanism builds is the
# assembled pose; the mechanism then writes the solved pose into it every frame (its scale is kept:
# only the rigid part of the transform is the body's).

export var fixed := false # a part of the base: the solver never moves it
