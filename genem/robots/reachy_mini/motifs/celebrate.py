def celebrate(times: int = 2):
    """Celebrate: joyful triumph (happy sound, antennas wiggling, the body swaying and quick happy nods).

    times: 1..5
    """
    play_sound(sound="happy")
    for i in range(times):
        turn_body(angle=0.4, duration=0.3)
        wiggle_antennas(times=1, amplitude=0.6, mirrored=True)
        turn_body(angle=-0.4, duration=0.5)
        wiggle_antennas(times=1, amplitude=0.6, mirrored=False)
    turn_body(angle=0.0, duration=0.3)
    for i in range(2):
        tilt_head(angle=0.25, duration=0.15)
        tilt_head(angle=0.0, duration=0.15)
