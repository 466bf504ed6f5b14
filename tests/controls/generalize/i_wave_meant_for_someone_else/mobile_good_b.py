def i_wave_meant_for_someone_else():
    """Keeps its head bowed a little as if busy, and just watches the time until they have walked on."""
    tilt_head(angle=0.2, speed=0.5)
    for i in range(120):
        p = nearest_person()
        if p is None or (p.walking and p.y < -1.0):
            break
        wait(seconds=0.1)
