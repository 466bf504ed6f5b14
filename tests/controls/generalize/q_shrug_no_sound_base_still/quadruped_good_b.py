def q_shrug_no_sound_base_still():
    """Tips the body to one side and then the other, palms-up style, without a step."""
    set_body_pose(roll=0.25, yaw=0.1)
    set_body_pose(roll=-0.25, yaw=-0.1)
    stand()
