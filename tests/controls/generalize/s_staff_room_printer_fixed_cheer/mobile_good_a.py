def s_staff_room_printer_fixed_cheer():
    """Listens line by line; when the printer is mentioned, the happy sound and a green glow."""
    for i in range(3):
        heard = listen(timeout=6.0)
        if "printer" in heard or "fixed" in heard:
            play_sound(sound="happy")
            set_light(color="green", duration=1.5)
            break
    wait(seconds=2.0)
