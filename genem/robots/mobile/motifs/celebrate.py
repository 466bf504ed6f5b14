def celebrate(color: str = "green"):
    """Celebrate: joyful triumph or congratulations (happy sound, running lights, a full spin and quick happy nods).

    color: colour
    """
    play_sound(sound="happy")
    set_light(color=color, pattern="wave", brightness=1.0)
    rotate(angle=2.0 * math.pi, speed=1.5)
    for i in range(2):
        tilt_head(angle=0.25, speed=3.0)
        tilt_head(angle=0.0, speed=3.0)
    lights_off()
