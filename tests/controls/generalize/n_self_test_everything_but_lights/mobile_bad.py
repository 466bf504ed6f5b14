def n_self_test_everything_but_lights():
    """Everything including a green light (wrong: everything except the lights)."""
    set_light(color="green")
    pan_head(angle=0.5)
    look_forward()
    play_sound(sound="beep")
    rotate(angle=2 * math.pi)
    lights_off()
