def q_look_confused_in_blue():
    """Blinking blue, twists its body to look left, then right, with the confused sound."""
    set_leds(color="blue", pattern="blink", duration=3.0)
    play_sound(sound="confused")
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    stand()
