def r_right_shoulder_chime():
    """Twists the body right, chimes while twisted, straightens."""
    set_body_pose(yaw=-0.45)
    play_sound(sound="chime")
    wait(seconds=0.9)
    stand()
