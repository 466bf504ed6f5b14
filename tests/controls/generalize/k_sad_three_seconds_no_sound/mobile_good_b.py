def k_sad_three_seconds_no_sound():
    """A slow droop with a dim blue glow and the head turned a little aside, then back."""
    set_light(color="blue", brightness=0.2)
    tilt_head(angle=0.6, speed=0.4)
    pan_head(angle=0.2, speed=0.3)
    wait(seconds=1.2)
    look_forward(speed=0.6)
    lights_off()
