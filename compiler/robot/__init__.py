"""Robot descriptions: model data, closed-form kinematics, link solids, configuration data, margins.

Immutable values (pinocchio's Model); scratch lives with the caller.
"""
