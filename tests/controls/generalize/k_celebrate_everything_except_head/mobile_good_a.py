def k_celebrate_everything_except_head():
    """Flashing pink, the happy sound and a full spin, head held still."""
    set_light(color="pink", pattern="blink")
    play_sound(sound="happy")
    rotate(angle=2 * math.pi)
    play_sound(sound="chime")
    wait(seconds=1.0)
    lights_off()
