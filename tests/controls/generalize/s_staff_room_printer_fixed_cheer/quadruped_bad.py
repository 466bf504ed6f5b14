def s_staff_room_printer_fixed_cheer():
    """Cheers only once they've said everything (wrong: too late, not when they mention the printer)."""
    for i in range(3):
        listen(timeout=6.0)
    wait(seconds=1.0)
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=2)
