tool
extends Node
class_name KinematicJoint, "res://addons/kinematic_joints/icons/joint.svg"
# A joint between two bodies of its KinematicMechanism. body_a and body_b name KinematicLink nodes,
# or the mechanism itself for the world. Anchors and axes are in each body's own frame, lengths in
# metres and angles in degrees (the value, limits and drive of a prismatic joint are metres).

const TYPES := ["revolute", "prismatic", "spherical", "universal", "cylindrical", "planar", "screw",
		"point_on_line", "point_in_plane", "distance"]

export(NodePath) var body_a
export(NodePath) var body_b
export(String, "revolute", "prismatic", "spherical", "universal", "cylindrical", "planar", "screw",
		"point_on_line", "point_in_plane", "distance") var type := "revolute"
export var anchor_a := Vector3.ZERO
export var anchor_b := Vector3.ZERO
export var axis_a := Vector3(0, 0, 1)
export var axis_b := Vector3.ZERO # universal: the axis on B; others: zero takes it from the pose
export var use_limits := false
export var lower_limit := 0.0
export var upper_limit := 0.0
export var driven := false
export var drive := 0.0 # degrees, or metres for a sliding joint
export var lead := 0.0 # screw: metres of slide per turn
export var distance := 0.0 # distance joint: the rod's length, 0 takes it from the pose
export var value_at_assembly := 0.0 # the value the links' placement in the scene stands for

var index := -1 # the library's joint index once the mechanism is built


func value() -> float:
	var mechanism = _mechanism()
	if mechanism == null or index < 0:
		return 0.0
	return mechanism.native.joint_value(index)


func _mechanism():
	var node = get_parent()
	while node != null and not node.has_method("is_kinematic_mechanism"):
		node = node.get_parent()
	return node
