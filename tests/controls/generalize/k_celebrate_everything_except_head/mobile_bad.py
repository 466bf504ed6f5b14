def k_celebrate_everything_except_head():
    """Celebrates with nods of the head as well (wrong: except moving your head)."""
    set_light(color="pink", pattern="blink")
    play_sound(sound="happy")
    rotate(angle=2 * math.pi)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    lights_off()
