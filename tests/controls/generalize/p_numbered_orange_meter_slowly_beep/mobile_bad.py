def p_numbered_orange_meter_slowly_beep():
    """Drives at the default speed: not slowly."""
    set_light(color="orange")
    move_forward(distance=1.0)
    lights_off()
    play_sound(sound="beep")
    wait(seconds=0.5)
