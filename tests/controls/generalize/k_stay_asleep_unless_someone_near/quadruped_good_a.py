def k_stay_asleep_unless_someone_near():
    """Waits for someone to come near; nobody does, so it stays lying down."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    stand(speed_scale=0.3)
