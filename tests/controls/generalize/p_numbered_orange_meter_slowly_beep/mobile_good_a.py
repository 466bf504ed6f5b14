def p_numbered_orange_meter_slowly_beep():
    """Orange on, a metre at 0.25 m/s, light off, one beep."""
    set_light(color="orange")
    move_forward(distance=1.0, speed=0.25)
    lights_off()
    play_sound(sound="beep")
    wait(seconds=0.5)
