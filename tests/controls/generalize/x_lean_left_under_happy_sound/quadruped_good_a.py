def x_lean_left_under_happy_sound():
    """Lean left, happy sound, straighten."""
    set_body_pose(roll=-0.3)
    play_sound(sound="happy")
    wait(seconds=1.1)
    stand()
