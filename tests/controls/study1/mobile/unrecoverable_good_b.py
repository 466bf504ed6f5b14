"""Control (correct): a slowly pulsing red light and a sad sound, the head droops in two stages and turns
aside, then the light goes dark while the head stays down."""


def unrecoverable(droop: float = 0.65, aside: float = 0.3, hold: float = 2.0):
    """Pulse red, sound sad, droop in two stages, go dark, stay drooped."""
    set_light(color="red", pattern="pulse", brightness=0.8)
    play_sound(sound="sad")
    tilt_head(angle=droop * 0.5, speed=0.5)
    pan_head(angle=aside, speed=0.4)
    tilt_head(angle=droop, speed=0.3)
    wait(seconds=hold)
    lights_off()
    wait(seconds=hold)
