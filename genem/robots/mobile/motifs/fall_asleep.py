def fall_asleep(seconds: float = 3.0):
    """Fall asleep: go to sleep or rest (the head sinks slowly to hang down while the light fades out, and it sleeps).

    seconds: 1.0..30.0 s
    The head sinks over up to 1.5 s; it then sleeps, head down, for the given time.
    """
    look_forward(speed=1.0)
    sink = min(1.5, seconds / 2)
    for i in range(10):
        set_light(color="blue", pattern="solid", brightness=0.5 * (9 - i) / 10)
        tilt_head(angle=0.7 * (i + 1) / 10, speed=0.7 / sink)
    lights_off()
    wait(seconds=max(0.0, seconds - sink))
