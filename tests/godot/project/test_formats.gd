extends SceneTree
# Imported files through the addon: an MJCF model with loops (MuJoCo Menagerie's Robotiq 2F-85) and
# a URDF one (Drake's four-bar), each loaded by a KinematicMechanism from its file (read by Godot)
# and saved back by the library as JSON, must give exactly the text the C library gives for the same
# file (kj_godot_reference import, run by run_tests.sh), and a KinematicLink for each body.

const Mechanism = preload("res://addons/kinematic_joints/kinematic_mechanism.gd")

var failures := 0


func _initialize() -> void:
	for file in ["res://robotiq_2f85.xml", "res://drake_four_bar.urdf"]:
		var mechanism = Mechanism.new()
		mechanism.name = file.get_file().get_basename()
		mechanism.mechanism_file = file
		mechanism.assemble_on_build = 2 # Never: the file as imported, as the C library saved it
		mechanism.solve_in_physics = false
		root.add_child(mechanism)
		if not _expect(mechanism.built, "%s did not build" % file):
			continue
		var expected := File.new()
		expected.open(file.get_basename() + ".expected.json", File.READ)
		var want := expected.get_as_text()
		expected.close()
		_expect(mechanism.native.save_json() == want, "%s: the addon's mechanism saves to other JSON than the C library's import" % file)
		_expect(mechanism.links.size() == mechanism.native.body_count(), "%s: not a link per body" % file)
		_expect(mechanism.links.size() > 1, "%s: no bodies" % file)
	print("imported files in Godot: %d failures" % failures)
	quit(1 if failures > 0 else 0)


func _expect(condition: bool, message: String) -> bool:
	if not condition:
		failures += 1
		printerr("FAIL: " + message)
	return condition
