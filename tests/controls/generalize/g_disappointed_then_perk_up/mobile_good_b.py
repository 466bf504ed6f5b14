def g_disappointed_then_perk_up():
    """A dim blue glow, the head down and a little to the side, the sad sound, then perk up with a happy one."""
    set_light(color="blue", brightness=0.3)
    tilt_head(angle=0.5, speed=0.8)
    pan_head(angle=-0.3, speed=0.5)
    play_sound(sound="sad")
    wait(seconds=2.5)
    lights_off()
    look_forward(speed=2.0)
    play_sound(sound="happy")
