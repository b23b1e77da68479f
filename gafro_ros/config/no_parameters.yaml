# Further private parameters of inverse_kinematics_node (inverse_kinematics.launch's `parameters`): none.
{}
