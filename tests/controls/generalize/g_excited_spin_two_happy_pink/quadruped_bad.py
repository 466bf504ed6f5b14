def g_excited_spin_two_happy_pink():
    """Two happy sounds and pink, but only a little wiggle of the body (wrong: no spin)."""
    set_leds(color="pink", pattern="blink", duration=3.0)
    play_sound(sound="happy")
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    set_body_pose(yaw=0.0)
    play_sound(sound="happy")
