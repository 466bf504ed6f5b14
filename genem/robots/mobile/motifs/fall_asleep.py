def fall_asleep(seconds: float = 3.0):
    """Fall asleep: go to sleep or rest (the head sinks slowly to hang down while the light fades out).

    seconds: 1.0..7.0 s
    """
    look_forward(speed=1.0)
    for i in range(10):
        set_light(color="blue", pattern="solid", brightness=0.5 * (9 - i) / 10)
        tilt_head(angle=0.7 * (i + 1) / 10, speed=0.7 / seconds)
    lights_off()
