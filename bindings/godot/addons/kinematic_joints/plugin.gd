tool
extends EditorPlugin
# The editor side: the addon's node types in the Create Node dialog, and a Validate button in the 3D
# editor's toolbar for the selected KinematicMechanism (its messages go to the Output panel).

const BASE := "res://addons/kinematic_joints/"

var _validate_button: Button = null


func _enter_tree() -> void:
	add_custom_type("KinematicMechanism", "Spatial", load(BASE + "kinematic_mechanism.gd"), load(BASE + "icons/mechanism.svg"))
	add_custom_type("KinematicLink", "Spatial", load(BASE + "kinematic_link.gd"), load(BASE + "icons/link.svg"))
	add_custom_type("KinematicJoint", "Node", load(BASE + "kinematic_joint.gd"), load(BASE + "icons/joint.svg"))
	add_custom_type("KinematicBatch", "Node", load(BASE + "kinematic_batch.gd"), load(BASE + "icons/batch.svg"))
	_validate_button = Button.new()
	_validate_button.text = "Validate mechanism"
	_validate_button.hide()
	_validate_button.connect("pressed", self, "validate_selected")
	add_control_to_container(CONTAINER_SPATIAL_EDITOR_MENU, _validate_button)


func _exit_tree() -> void:
	remove_custom_type("KinematicMechanism")
	remove_custom_type("KinematicLink")
	remove_custom_type("KinematicJoint")
	remove_custom_type("KinematicBatch")
	remove_control_from_container(CONTAINER_SPATIAL_EDITOR_MENU, _validate_button)
	_validate_button.free()
	_validate_button = null


func handles(object: Object) -> bool:
	return object is Node and object.has_method("is_kinematic_mechanism")


func make_visible(visible: bool) -> void:
	if _validate_button != null:
		_validate_button.visible = visible


func edit(object: Object) -> void:
	_selected = object


var _selected: Node = null


# Builds the selected mechanism in the library (from its nodes, or from its file, whose links it
# places at the assembled pose) and validates it; the report goes to the Output panel.
func validate_selected() -> Dictionary:
	if _selected == null:
		return {}
	return validate_mechanism(_selected)


static func validate_mechanism(mechanism: Node) -> Dictionary:
	if not mechanism.build():
		return {}
	var result: Dictionary = mechanism.validate()
	print("%s: mobility %d, undriven %d, %d errors, %d warnings" % [mechanism.name, result.get("mobility", -1),
			result.get("undriven_dof", -1), result.get("error_count", 0), result.get("warning_count", 0)])
	return result
