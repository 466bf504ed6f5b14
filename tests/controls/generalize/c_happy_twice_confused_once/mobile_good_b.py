def c_happy_twice_confused_once(times: int = 2):
    """Two happy sounds with a yellow light, then a head tilt with the confused sound."""
    set_light(color="yellow", pattern="solid", duration=2.4)
    for i in range(times):
        play_sound(sound="happy")
        wait(seconds=1.2)
    tilt_head(angle=0.2, speed=1.0)
    play_sound(sound="confused")
    wait(seconds=1.0)
    look_forward(speed=1.0)
