def s_staff_room_printer_fixed_cheer():
    """When they say they fixed the printer, waves a paw with the happy sound."""
    for i in range(3):
        heard = listen(timeout=6.0)
        if "fixed" in heard:
            play_sound(sound="happy")
            wave_front_leg(leg="right", times=2)
            break
