def o_look_disappointed_lights_off():
    """A sad sound and the head slowly sinking, held two seconds, then slowly back up; no light."""
    play_sound(sound="sad")
    tilt_head(angle=0.5, speed=0.5)
    wait(seconds=2.0)
    tilt_head(angle=0.0, speed=0.5)
