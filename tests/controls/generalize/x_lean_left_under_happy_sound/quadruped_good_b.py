def x_lean_left_under_happy_sound():
    """Sound and lean started together, a smaller lean, level pose at the end."""
    play_sound(sound="happy")
    set_body_pose(roll=-0.25, speed_scale=1.0)
    wait(seconds=0.8)
    set_body_pose(roll=0.0, speed_scale=0.8)
