def q_look_confused_in_blue():
    """Blue light and the confused sound while glancing left, then right, then back to the front."""
    set_light(color="blue")
    play_sound(sound="confused")
    pan_head(angle=0.5, speed=1.2)
    pan_head(angle=-0.5, speed=1.2)
    look_forward()
    lights_off()
